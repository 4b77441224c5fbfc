# Energy conservation on the default demo (issue 13), the oblique elastic
# cylinder (../cylinder_oblique.yaml: 20,736 hex8, 40 m/s down, 20 m/s
# along x, spinning at 500 rad/s, 150 us), with and without friction, over
# the linear bulk-viscosity coefficient (0, the default 0.06, 0.3; the
# quadratic one stays 1.5) and the hourglass model (viscous 0.1, the demo's;
# stiffness 0.1; none): where the impact's energy goes. 18 runs on the
# demo's own mesh. plot_energy_stack.py draws the energies against time,
# stacked, for four of them (cylinder_energy/stack.png).
# Regenerate (about 6 min on 2 cores):
#   ./build/release/engine/impact study demos/studies/cylinder_energy.yaml
#   /usr/bin/python3 demos/studies/plot_energy_stack.py demos/studies/cylinder_energy
scene: ../cylinder_oblique.yaml
out: cylinder_energy
parallel: 2
set:
  output.frames: 0
  bodies.0.hourglass.coefficient: 0.1
vary:
  contacts.0.friction: [0.0, 0.3]
  bulk_viscosity.linear: [0.0, 0.06, 0.3]
  bodies.0.hourglass.model: [viscous, stiffness, none]
metrics:
  rebound: {column: cylinder.vz, measure: end}
  spin: {column: cylinder.wy, measure: end}
  kinetic_end: {column: kinetic, measure: end}
  internal_end: {column: internal, measure: end}
  hourglass_end: {column: hourglass, measure: end}
  contact_end: {column: contact_work, measure: end}
  friction_end: {column: friction_dissipation, measure: end}
charts:
  - {x: bulk_viscosity.linear, y: internal_end, series: bodies.0.hourglass.model}
  - {x: bulk_viscosity.linear, y: hourglass_end, series: bodies.0.hourglass.model}
  - {x: bulk_viscosity.linear, y: rebound, series: bodies.0.hourglass.model}
  - {x: bulk_viscosity.linear, y: max_abs_energy_error, series: bodies.0.hourglass.model, log_y: true}
