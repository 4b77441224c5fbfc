# Hertz impact, Chung & Ooi (2011) test 1 as one glass sphere at 10 m/s on
# the rigid frictionless symmetry plane (REFERENCES.md): F_max = 10.70 kN,
# t_c = 40.3 us. Axisymmetric half disc, 60 cells along the radius.
# Measured (issue 3 note): peak 11.18 kN (+4.5%), contact 39.0 us (-3.2%).
# The finite ball itself peaks 5.5% above the half-space formula at this
# speed (tests/verification/test_hertz.cpp, finite_ball.hpp).
dimension: axisymmetric
end_time: 60.0e-6
materials:
  glass: {model: elastic, density: 2800, young: 48.0e9, poisson: 0.2}
bodies:
  - name: ball
    type: deformable
    material: glass
    mesh: {generate: disc, radius: 0.010, cells: {radial: 60}, half: true, origin: [0, 0.0100001]}
    element: quad4
    initial_velocity: [0, -10.0]
  - name: wall
    type: surface
    shape: {plane: {point: [0, 0], normal: [0, 1]}}
contacts:
  - {pair: [ball, wall]}
output:
  dir: out/hertz
  frames: 31
  history_interval: 2.0e-7
  probes:
    - {pair: [ball, wall], quantity: normal_force}
    - {body: ball, quantity: velocity}
