# bad input: a rigid ball placed 5 mm into a plate (ran to 'completed' with -1788 J of contact work) (issue 14, defect 10)
# line: 20
# key: contacts.0
# message: 1 node of body 'plate' is inside 'ball' at t = 0, up to 0.005 m deep (node 302 at (0, 0, 0))
end_time: 1.0e-5
materials:
  al: {model: elastic, density: 2700, young: 70.0e9, poisson: 0.3}
  steel: {model: rigid, density: 7800}
bodies:
  - name: plate
    type: deformable
    material: al
    mesh: {generate: box, size: [0.1, 0.1, 0.01], cells: [10, 10, 2], origin: [-0.05, -0.05, -0.01]}
  - name: ball
    type: rigid
    material: steel
    shape: {sphere: {center: [0, 0, 0.005], radius: 0.01}}
    initial_velocity: [0, 0, -10]
contacts:
  - pair: [plate, ball]
boundary_conditions:
  - nodes: {body: plate, box: [[-1, -1, -1], [1, 1, -0.0099]]}
    fix: [x, y, z]
output:
  frames: 2
