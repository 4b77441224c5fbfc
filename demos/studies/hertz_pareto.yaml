# Speed against accuracy (issue 13): the Hertz impact, Chung & Ooi (2011)
# test 1 (../hertz/hertz_axisymmetric.yaml: a glass sphere at 10 m/s on the
# rigid frictionless symmetry plane, axisymmetric quad4), at four meshes (20
# to 60 cells along the radius) with the bi-potential contact and with
# penalty (its default scale 0.1, the step lowered for its springs at cfl
# 0.9). Errors against the closed form of REFERENCES.md: F_max = 10.70 kN,
# t_c = 40.3 us (the finite ball itself peaks about 5.5% above the
# half-space formula at this speed: tests/verification/test_hertz.cpp, so
# the force error has a floor of that order).
# parallel: 1 because wall time is a metric (each run takes both threads).
# Regenerate (about 10 s):
#   ./build/release/engine/impact study demos/studies/hertz_pareto.yaml
scene: ../hertz/hertz_axisymmetric.yaml
out: hertz_pareto
parallel: 1
set:
  output.frames: 0
vary:
  contacts.0.method: [bipotential, penalty]
  bodies.0.mesh.cells.radial: [20, 30, 40, 60]
metrics:
  peak_force: {column: ball~wall.fn, measure: max, reference: 10.70e3}
  contact_time: {column: ball~wall.fn, measure: duration_nonzero, reference: 40.3e-6}
charts:
  - {kind: pareto, x: wall_seconds, y: peak_force.error, series: contacts.0.method, log_x: true, log_y: true}
  - {kind: pareto, x: wall_seconds, y: contact_time.error, series: contacts.0.method, log_x: true, log_y: true}
