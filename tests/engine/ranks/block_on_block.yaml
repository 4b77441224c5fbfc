# Block on block with friction (the block-on-block of tests/bench/bench_contact.cpp
# and tests/verification/test_body_contact.cpp, coarser): an aluminium block
# lands sliding on a clamped aluminium base, mu 0.3, under gravity. Two-pass
# body contact with mortar weights: under mpirun every rank holds the two
# surfaces and solves the contacts alike (engine/ranks/README.md).
title: block on block with friction, CI-sized
end_time: 40.0e-6
gravity: [0, 0, -9.81]
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.33}
bodies:
  - name: base
    type: deformable
    material: al
    mesh: {generate: box, size: [0.12, 0.12, 0.004], cells: [24, 24, 2], origin: [-0.01, -0.01, -0.004]}
    element: hex8
  - name: block
    type: deformable
    material: al
    mesh: {generate: box, size: [0.1, 0.1, 0.01], cells: [19, 19, 2], origin: [0, 0, 1.0e-7]}
    element: hex8
    initial_velocity: [1.0, 0, -0.5]
contacts:
  - {pair: [block, base], friction: 0.3}
boundary_conditions:
  - {nodes: {body: base, box: [[-1, -1, -1], [1, 1, -0.004]]}, fix: [x, y, z]}
output:
  dir: out/block_on_block
  frames: 5
  fields: [displacement, velocity, stress, contact_force]
  history_interval: 1.0e-6
  probes:
    - {body: block, quantity: velocity}
    - {pair: [block, base], quantity: normal_force}
    - {pair: [block, base], quantity: tangential_force}
