# Stability of the time step (issue 13) on the default demo, the oblique
# elastic cylinder with friction 0.3 (../cylinder_oblique.yaml: 40 m/s down,
# 20 m/s along x, spinning at 500 rad/s, 150 us), swept over the safety factor
# on the element stable step, cfl 0.3 to 1.4, with allow_unstable: with the
# ground where the cylinder strikes it (contact with friction) and 1 m below
# (free flight, no contact within the run). On a coarser mesh than the
# demo's (radial 6, axial 24: 2,592 hex8 instead of 20,736; a full-mesh run
# at cfl 0.9 takes 16 s, this one about 1 s) so that the 30 runs take half a minute;
# the README says what the demo's own mesh gives at the limit.
# Regenerate (about 25 s):
#   ./build/release/engine/impact study demos/studies/cylinder_cfl.yaml
scene: ../cylinder_oblique.yaml
out: cylinder_cfl
parallel: 2
set:
  time_step.allow_unstable: true
  output.frames: 0
  bodies.0.mesh.cells: {radial: 6, axial: 24}
vary:
  bodies.1.shape.plane.point.2: [0.0, -1.0]
  time_step.cfl: [0.3, 0.5, 0.7, 0.9, 1.0, 1.05, 1.1, 1.11, 1.12, 1.13, 1.14, 1.15, 1.2, 1.3, 1.4]
metrics:
  rebound: {column: cylinder.vz, measure: end}
  spin: {column: cylinder.wy, measure: end}
charts:
  - {x: time_step.cfl, y: max_abs_energy_error, series: bodies.1.shape.plane.point.2, log_y: true}
  - {x: time_step.cfl, y: steps, series: bodies.1.shape.plane.point.2}
