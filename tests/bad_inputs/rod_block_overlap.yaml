# bad input: a rod lying closer to a block's top face than its radius at t = 0 (its nodes' spheres in the block)
# line: 20
# key: contacts.0
# message: 11 nodes of body 'wire' are inside 'block' at t = 0, up to 0.0005 m deep
end_time: 1.0e-3
materials:
  steel: {model: elastic, density: 7800, young: 2.1e11, poisson: 0.3}
bodies:
  - name: wire
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.001}
    mesh: {generate: rod, length: 0.1, cells: 10, axis: x, origin: [0, 0, 0.0005]}
  - name: block
    type: deformable
    material: steel
    mesh: {generate: box, size: [0.12, 0.04, 0.01], cells: [6, 2, 1], origin: [-0.01, -0.02, -0.01]}
contacts:
  - pair: [wire, block]
output: {frames: 0}
