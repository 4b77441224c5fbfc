# The Coulomb test (REFERENCES.md "Coulomb friction", a seed example): a
# steel block thrown along a rigid plane at v0 = 1 m/s under gravity, with
# Coulomb friction mu = 0.5. Closed form: it decelerates at mu g and stops
# at t = v0 / (mu g) = 0.204 s after sliding v0^2 / (2 mu g) = 0.102 m; its
# kinetic energy is 1/2 m (v0 - mu g t)^2 until then (m = 0.0312 kg,
# 15.6 mJ at the start). Run for both contact methods by coulomb_block.yaml.
# Mesh 4 x 4 x 2 (5 mm cubes): the first try, 2 x 2 x 1 (one layer of 10 mm
# cubes), blows up at cfl 0.9 within 36 to 60 steps even in free flight
# without gravity or contact (stable at cfl 0.8; 1 x 1 x 1 and 2 x 2 x 2
# are stable): demos/seeds/README.md.
title: Coulomb block sliding on a plane
dimension: 3d
end_time: 0.25
gravity: [0, 0, -9.81]
materials:
  steel: {model: elastic, density: 7800, young: 210.0e9, poisson: 0.3}
bodies:
  - name: block
    type: deformable
    material: steel
    mesh: {generate: box, size: [0.02, 0.02, 0.01], cells: [4, 4, 2], origin: [0, 0, 1.0e-9]}
    element: hex8
    initial_velocity: [1.0, 0, 0]
  - name: ground
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
contacts:
  - {pair: [block, ground], method: bipotential, friction: 0.5}
output:
  dir: out/coulomb_block
  frames: 6
  history_interval: 1.0e-3
  probes:
    - {body: block, quantity: velocity}
    - {body: block, quantity: position}
    - {pair: [block, ground], quantity: normal_force}
    - {pair: [block, ground], quantity: tangential_force}
