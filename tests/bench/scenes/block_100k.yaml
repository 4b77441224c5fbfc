title: elastic block of 97,336 hex8 falling on a plane (issue 12 speed target)
dimension: 3d
end_time: 2.0e-5
materials:
  steel: {model: elastic, density: 7800, young: 200.0e9, poisson: 0.3}
bodies:
  - name: block
    type: deformable
    material: steel
    mesh: {generate: box, size: [0.046, 0.046, 0.046], cells: [46, 46, 46], origin: [0, 0, 1.0e-6]}
    element: hex8
    hourglass: {model: viscous, coefficient: 0.1}
    initial_velocity: [0, 0, -50.0]
  - name: floor
    type: surface
    shape: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
contacts:
  - {pair: [block, floor], friction: 0.0}
output:
  dir: out/bench_block100k
  frames: 0
  history_interval: 1.0e-7
