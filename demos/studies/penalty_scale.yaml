# Stability of penalty contact (issue 13): the 1D bar striking a rigid wall
# (../bar/bar.yaml: 100 hex8, aluminium, 10 m/s, 60 us) with the contact's
# method crossed with the penalty stiffness scale, 0.01 to 1000 (a node's
# spring is scale x rho c^2 / L x its area, engine/contact/README.md), under
# two step rules:
#   {cfl: 0.9}: 0.9 of the stable step, which folds the springs in
#     (2 / sqrt((2 / dt_e)^2 + k / m), REFERENCES.md "Stable step"): stable
#     by construction, the cost is in the steps;
#   {fixed: 1.66e-7, allow_unstable: true}: the bi-potential's own step on
#     this mesh (at cfl 0.9 it takes 1.77e-7 s at the start and 1.66e-7 s
#     over most of the run, 362 steps), kept whatever the springs: where
#     penalty fails.
# The bi-potential ignores the scale: its runs are one point repeated along
# the x axis (a flat line), the reference beside penalty.
# Regenerate (about 30 s):
#   ./build/release/engine/impact study demos/studies/penalty_scale.yaml
scene: ../bar/bar.yaml
out: penalty_scale
parallel: 2
set:
  output.frames: 0
vary:
  time_step: [{cfl: 0.9}, {fixed: 1.66e-7, allow_unstable: true}]
  contacts.0.method: [bipotential, penalty]
  contacts.0.penalty.scale: [0.01, 0.03, 0.1, 0.3, 1, 3, 10, 30, 100, 300, 1000]
metrics:
  penetration: {column: bar.zmin, measure: max_below, value: 0.0}
  rebound: {column: bar.vz, measure: end, reference: 10.0}
  contact_time: {column: bar~wall.fn, measure: duration_nonzero, reference: 39.28e-6}
charts:
  - {x: contacts.0.penalty.scale, y: max_abs_energy_error, series: contacts.0.method, log_x: true, log_y: true}
  - {x: contacts.0.penalty.scale, y: penetration, series: contacts.0.method, log_x: true, log_y: true}
  - {x: contacts.0.penalty.scale, y: steps, series: contacts.0.method, log_x: true, log_y: true}
  - {x: contacts.0.penalty.scale, y: rebound.error, series: contacts.0.method, log_x: true, log_y: true}
