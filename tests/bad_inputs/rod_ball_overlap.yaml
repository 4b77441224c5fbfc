# bad input: a rod whose centreline passes nearer a rigid ball's centre than R + r at t = 0 (between two of its nodes)
# line: 22
# key: contacts.0
# message: 1 segment of body 'wire' is inside 'ball' at t = 0, up to 0.0005 m deep (element 5, between nodes 5 and 6, its point nearest the centre at (0, 0, 0.0105))
end_time: 1.0e-3
materials:
  steel: {model: elastic, density: 7800, young: 2.1e11, poisson: 0.3}
  hard: {model: rigid, density: 7800}
bodies:
  - name: wire
    type: deformable
    material: steel
    element: rod
    section: {radius: 0.001}
    mesh: {generate: rod, length: 0.1, cells: 10, axis: x, origin: [-0.055, 0, 0.0105]}
  - name: ball
    type: rigid
    material: hard
    shape: {sphere: {center: [0, 0, 0], radius: 0.01}}
    motion: fixed
contacts:
  - pair: [wire, ball]
output: {frames: 0}
