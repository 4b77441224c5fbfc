# Rubber block pressed, then sheared slowly, on a rigid plane with friction
# (a seed example of issue 13; the study rubber.yaml sweeps the material and
# mu). A 10 x 10 x 5 mm block (10 x 10 x 5 hex8) resting on the plane z = 0;
# its top face is driven by motion: {table}: pressed down at 0.05 m/s for
# 10 ms (0.5 mm, 10% nominal strain), held 2 ms, then sheared along x at
# 0.05 m/s for 60 ms (3 mm), each change of speed ramped over 1 ms. The
# shear force is the contact's tangential force (block~ground.ft), the
# blocking load its largest value, where the bottom lets go.
# Materials: fits to Treloar's (1944) rubber data, as commonly quoted:
# Mooney-Rivlin c10 = 0.1863 MPa, c01 = 0.00979 MPa (shear modulus
# 2 (c10 + c01) = 0.392 MPa); Ogden (1972), three terms, mu = [0.63,
# 0.0012, -0.01] MPa, alpha = [1.3, 5.0, -2.0] (shear modulus
# sum mu_k alpha_k / 2 = 0.422 MPa). Bulk modulus 20 MPa for both (K / G
# about 50, Poisson's ratio 0.49): nearly incompressible, with a wave speed
# (140 m/s) that keeps the step near 4 us.
# Elements: hex8_full (2x2x2 points). One-point hex8 with the stiffness
# hourglass control (0.05) went unstable once the bottom slipped: the
# hourglass energy grew to 13 mJ and the internal energy fell below zero
# by the end of the shear (the frames showed the sides crumpled), which
# the energy balance, closing, did not flag. K / G = 50 locks the full
# integration only mildly (nu = 0.49).
title: rubber block, press then shear
end_time: 0.073
materials:
  mooney: {model: mooney_rivlin, density: 1100, c10: 0.1863e6, c01: 0.00979e6, bulk: 20.0e6}
  ogden: {model: ogden, density: 1100, mu: [0.63e6, 0.0012e6, -0.01e6], alpha: [1.3, 5.0, -2.0], bulk: 20.0e6}
bodies:
  - name: block
    type: deformable
    material: mooney
    mesh: {generate: box, size: [0.01, 0.01, 0.005], cells: [10, 10, 5], origin: [-0.005, -0.005, 0]}
    element: hex8_full
  - name: ground
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
contacts:
  - {pair: [block, ground], method: bipotential, friction: 0.5}
boundary_conditions:
  - nodes: {body: block, box: [[-1, -1, 0.005], [1, 1, 1]]}
    motion:
      table:
        - [0, 0, 0, 0]
        - [1.0e-3, 0, 0, -0.05]
        - [1.0e-2, 0, 0, -0.05]
        - [1.1e-2, 0, 0, 0]
        - [1.2e-2, 0, 0, 0]
        - [1.3e-2, 0.05, 0, 0]
output:
  dir: out/rubber_block
  frames: 12
  fields: [displacement, velocity, stress, von_mises, contact_force]
  history_interval: 2.5e-4
  probes:
    - {pair: [block, ground], quantity: normal_force}
    - {pair: [block, ground], quantity: tangential_force}
    - {body: block, quantity: bbox}
