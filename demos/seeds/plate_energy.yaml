# The oblique impact of the elastic plate (../plate/plate.yaml: 41 x 80
# quad4, plane strain, steel, velocity (10, -17.32) m/s, friction 0.3, 200 us)
# with each contact method at the step it needs (cfl 0.9: the element step
# for the bi-potential, lowered by the springs for penalty at its default
# scale 0.1). The chart (energies against time, both methods) is drawn from
# the two runs' history.csv by plot_seeds.py; study.csv gives the steps and
# wall times. parallel: 1 because the wall times are compared.
# Regenerate both:
#   ./demos/seeds/regenerate.sh plate_energy
scene: ../plate/plate.yaml
out: plate_energy
parallel: 1
set:
  output.frames: 0
vary:
  contacts.0.method: [bipotential, penalty]
metrics:
  friction: {column: friction_dissipation, measure: end}
  rebound_vy: {column: plate.vy, measure: end}
  vx: {column: plate.vx, measure: end}
  spin: {column: plate.wz, measure: end}
charts:
  - {x: contacts.0.method, y: wall_seconds}
