# The limit of cylinder_cfl.yaml checked on the default demo's own mesh
# (../cylinder_oblique.yaml as it is: radial 12, axial 48, 20,736 hex8; about
# 15 s a completed run on 2 cores): cfl from 1 to 1.5, around the coarse
# mesh's limit (1.13 to 1.14), with contact, allow_unstable. Regenerate (about 2 min):
#   ./build/release/engine/impact study demos/studies/cylinder_cfl_full.yaml
scene: ../cylinder_oblique.yaml
out: cylinder_cfl_full
parallel: 1
set:
  time_step.allow_unstable: true
  output.frames: 0
vary:
  time_step.cfl: [1.0, 1.1, 1.14, 1.2, 1.25, 1.3, 1.35, 1.4, 1.5]
metrics:
  rebound: {column: cylinder.vz, measure: end}
  spin: {column: cylinder.wy, measure: end}
charts:
  - {x: time_step.cfl, y: max_abs_energy_error, log_y: true}
