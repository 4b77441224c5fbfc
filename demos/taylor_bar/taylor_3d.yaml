# Taylor bar, bilinear copper (REFERENCES.md; Wilkins & Guinan 1973 set-up):
# L0 = 32.4 mm, R0 = 3.2 mm, 227 m/s onto a rigid frictionless wall, 80 us.
# Converged codes: final length 21.42-21.48 mm, impact-face radius 7.11-7.22 mm.
title: Taylor bar, bilinear copper, 3D
dimension: 3d
end_time: 80.0e-6
materials:
  copper: {model: j2_plasticity, density: 8930, young: 117.0e9, poisson: 0.35,
           yield: 400.0e6, hardening: 100.0e6}
bodies:
  - name: bar
    type: deformable
    material: copper
    mesh: {generate: cylinder, radius: 3.2e-3, length: 32.4e-3, axis: y, cells: {radial: 8, axial: 60},
           origin: [0, 1.0e-8, 0]}
    element: hex8
    # hourglass: the default, viscous 0.1 (no key, so that a study can set
    # element hex8_full, which has no hourglass modes and refuses the key)
    initial_velocity: [0, -227.0, 0]
  - name: wall
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0, 1, 0]}}
contacts:
  - {pair: [bar, wall], friction: 0.0}
output:
  dir: out/taylor_3d
  frames: 41
  fields: [displacement, velocity, stress, von_mises, plastic_strain]
  history_interval: 4.0e-7
  probes:
    - {body: bar, quantity: bbox}
    - {body: bar, quantity: velocity}
    - {pair: [bar, wall], quantity: normal_force}
