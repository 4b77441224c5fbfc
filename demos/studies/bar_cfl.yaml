# Stability of the time step (issue 13): the 1D bar striking a rigid wall
# (../bar/bar.yaml: 100 hex8, aluminium, 10 m/s, 60 us) swept over the
# safety factor on the element stable step, cfl 0.3 to 1.4, with the wall
# where the bar touches it (contact) and 1 m below it (free flight, no
# contact within the run). Central difference is stable up to cfl 1 of the
# true stable step; the element estimate is conservative, so the
# failure cfl measures how conservative. Regenerate (about 10 s):
#   ./build/release/engine/impact study demos/studies/bar_cfl.yaml
scene: ../bar/bar.yaml
out: bar_cfl
parallel: 2
set:
  time_step.allow_unstable: true
  output.frames: 0
vary:
  bodies.1.shape.plane.point.2: [0.0, -1.0]
  time_step.cfl: [0.3, 0.5, 0.7, 0.9, 0.95, 1.0, 1.01, 1.02, 1.03, 1.04, 1.05, 1.1, 1.2, 1.4]
metrics:
  rebound: {column: bar.vz, measure: end}
  contact_time: {column: bar~wall.fn, measure: duration_nonzero, reference: 39.28e-6}
charts:
  - {x: time_step.cfl, y: max_abs_energy_error, series: bodies.1.shape.plane.point.2, log_y: true}
  - {x: time_step.cfl, y: steps, series: bodies.1.shape.plane.point.2}
