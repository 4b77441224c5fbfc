# Speed against accuracy (issue 13): the 3D Taylor bar
# (../taylor_bar/taylor_3d.yaml: bilinear copper, 227 m/s, 80 us) with the
# one-point hex8 (viscous hourglass control) against the fully integrated
# hex8_full (2x2x2, F-bar) at three meshes, cylinder cells radial x axial 3 x 22,
# 4 x 30 and 6 x 45 (the demo's 8 x 60 is left out: hex8_full, 6-7x the
# one-point element's cost per element-cycle, would take about 5 min on it). Errors against the converged codes of
# REFERENCES.md: final length 21.45 mm, the impact face's radius 7.17 mm.
# parallel: 1 because wall time is a metric (each run takes both threads).
# Regenerate (about 80 s):
#   ./build/release/engine/impact study demos/studies/taylor_3d_pareto.yaml
scene: ../taylor_bar/taylor_3d.yaml
out: taylor_3d_pareto
parallel: 1
set:
  output.frames: 0
vary:
  bodies.0.element: [hex8, hex8_full]
  bodies.0.mesh.cells: [{radial: 3, axial: 22}, {radial: 4, axial: 30}, {radial: 6, axial: 45}]
metrics:
  length: {columns: [bar.ymax, bar.ymin], measure: end_difference, reference: 21.45e-3}
  radius: {column: bar.xmax, measure: end, reference: 7.17e-3}
charts:
  - {kind: pareto, x: wall_seconds, y: length.error, series: bodies.0.element, log_x: true, log_y: true}
  - {kind: pareto, x: wall_seconds, y: radius.error, series: bodies.0.element, log_x: true, log_y: true}
  - {kind: pareto, x: us_per_element_cycle, y: radius.error, series: bodies.0.element, log_y: true}
