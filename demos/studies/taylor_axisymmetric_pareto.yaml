# Speed against accuracy (issue 13): the axisymmetric Taylor bar
# (../taylor_bar/taylor_axisymmetric.yaml: bilinear copper, 227 m/s, 80 us,
# one-point quad4 with viscous hourglass control) at five meshes, 4 x 40 to
# 16 x 160 cells (radial x axial). Errors against the converged codes of
# REFERENCES.md: final length 21.45 mm (the middle of 21.42-21.48), the
# impact face's radius 7.17 mm (converged; 7.11-7.22 across codes).
# parallel: 1 because wall time is a metric: runs at once would share the
# two cores and distort it (each run takes both threads).
# Regenerate (about 25 s):
#   ./build/release/engine/impact study demos/studies/taylor_axisymmetric_pareto.yaml
scene: ../taylor_bar/taylor_axisymmetric.yaml
out: taylor_axisymmetric_pareto
parallel: 1
set:
  output.frames: 0
vary:
  bodies.0.mesh.cells: [[4, 40], [6, 60], [8, 80], [12, 120], [16, 160]]
metrics:
  length: {columns: [bar.ymax, bar.ymin], measure: end_difference, reference: 21.45e-3}
  radius: {column: bar.xmax, measure: end, reference: 7.17e-3}
charts:
  - {kind: pareto, x: wall_seconds, y: length.error, log_x: true, log_y: true}
  - {kind: pareto, x: wall_seconds, y: radius.error, log_x: true, log_y: true}
