# bad input: two rods whose centrelines cross closer than the sum of their radii at t = 0
# line: 22
# key: contacts.0
# message: of the rods 'beam' and 'cross' is closer than the sum of their radii at t = 0
end_time: 1.0e-3
materials:
  steel: {model: elastic, young: 2.1e11, poisson: 0.3, density: 7800}
bodies:
  - name: beam
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.002}
    mesh: {generate: rod, length: 0.2, cells: 21, axis: x, origin: [-0.1, 0, 0]}
  - name: cross
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.002}
    mesh: {generate: rod, length: 0.1, cells: 11, axis: y, origin: [0, -0.05, 0.003]}
contacts:
  - pair: [beam, cross]
output: {frames: 0}
