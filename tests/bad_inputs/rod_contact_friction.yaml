# bad input: orthotropic friction on a rod (isotropic only)
# line: 25
# key: contacts.0.friction
# message: orthotropic friction on the rod 'wire' is not implemented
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
  - name: floor
    type: surface
    shape:
      plane: {point: [0, 0, -0.01], normal: [0, 0, 1]}
contacts:
  - pair: [wire, floor]
    friction: [0.3, 0.2]
output: {frames: 0}
