# bad input: a rod against a solid body (issue 15: rods meet analytic surfaces, rods and themselves, not solids yet)
# line: 24
# key: contacts.0.pair
# message: contact of the rod 'wire' with 'block' is not implemented yet
end_time: 1.0e-3
materials:
  steel:
    model: elastic
    density: 7800
    young: 2.1e11
    poisson: 0.3
bodies:
  - name: wire
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.001}
    mesh: {generate: rod, length: 0.1, cells: 10, axis: x}
  - name: block
    type: deformable
    material: steel
    mesh: {generate: box, size: [0.1, 0.1, 0.01], cells: [2, 2, 1], origin: [0, -0.05, -0.02]}
contacts:
  - pair: [wire, block]
output: {frames: 0}
