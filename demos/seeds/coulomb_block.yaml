# The Coulomb block (block_on_plane.yaml) with each contact method; the
# chart (kinetic energy against time beside the closed form) is drawn from
# the two runs' history.csv by plot_seeds.py. Regenerate both:
#   ./demos/seeds/regenerate.sh coulomb_block
scene: block_on_plane.yaml
out: coulomb_block
parallel: 2
set:
  output.frames: 0
vary:
  contacts.0.method: [bipotential, penalty]
metrics:
  stop_time: {column: block.vx, measure: first_crossing, value: 0.0, reference: 0.2039}
  slide: {column: block.cx, measure: end}
  friction: {column: friction_dissipation, measure: end}
charts:
  - {x: contacts.0.method, y: stop_time.error}
