# bad input: penalty contact of a rod with a solid (rods meet balls and solids' facets with the bipotential method only)
# line: 25
# key: contacts.0.method
# message: penalty contact with the rod 'wire' is not implemented (bipotential only)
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
    method: penalty
output: {frames: 0}
