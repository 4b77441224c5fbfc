# Energy conservation (issue 13): the 1D bar striking a rigid wall
# (../bar/bar.yaml: aluminium, 10 m/s, 60 us, cfl 0.9) at 40 to 640 hex8
# along its length, with the bi-potential contact and with penalty (its
# default scale 0.1, the step lowered for its springs). The closed form
# (REFERENCES.md): the bar rebounds at 10 m/s after 2 L / c = 39.28 us with
# all its energy in the rigid motion. What the discrete bar keeps instead:
# the rebound velocity, the energy left in ringing (internal at the end, and
# the kinetic energy beyond the rigid motion's, study.md's table), and what
# the contact took (contact_work, the energy its impulses or springs
# absorbed: the bi-potential's velocity-level impacts take energy out at
# each node's arrival).
# Regenerate (about 20 s):
#   ./build/release/engine/impact study demos/studies/bar_energy.yaml
scene: ../bar/bar.yaml
out: bar_energy
parallel: 2
set:
  output.frames: 0
vary:
  contacts.0.method: [bipotential, penalty]
  bodies.0.mesh.cells.2: [40, 80, 160, 320, 640]
metrics:
  rebound: {column: bar.vz, measure: end, reference: 10.0}
  kinetic_end: {column: kinetic, measure: end}
  internal_end: {column: internal, measure: end}
  contact_work_end: {column: contact_work, measure: end}
  contact_time: {column: bar~wall.fn, measure: duration_nonzero, reference: 39.28e-6}
charts:
  - {x: bodies.0.mesh.cells.2, y: rebound.error, series: contacts.0.method, log_x: true, log_y: true}
  - {x: bodies.0.mesh.cells.2, y: internal_end, series: contacts.0.method, log_x: true, log_y: true}
  - {x: bodies.0.mesh.cells.2, y: contact_work_end, series: contacts.0.method, log_x: true}
