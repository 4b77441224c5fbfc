# bad input: a node held by a motion and by another boundary condition
# line: 38
# key: boundary_conditions.1.motion
# message: node 16 of body 'bar' is held by boundary_conditions.0 and 1: a node with a motion takes no other boundary condition
end_time: 1.0e-6
time_step:
  cfl: 0.9
materials:
  al:
    model: elastic
    density: 2700
    young: 70.0e9
    poisson: 0.3
bodies:
  - name: bar
    type: deformable
    material: al
    mesh:
      generate: box
      size: [0.01, 0.01, 0.04]
      cells: [1, 1, 4]
      origin: [0, 0, 1.0e-7]
    element: hex8
    initial_velocity: [0, 0, -10.0]
  - name: wall
    type: surface
    shape:
      plane:
        point: [0, 0, 0]
        normal: [0, 0, 1]
contacts:
  - pair: [bar, wall]
    friction: 0.0
boundary_conditions:
  - nodes: {body: bar, box: [[-1, -1, 0.03], [1, 1, 1]]}
    fix: [x]
  - nodes: {body: bar, box: [[-1, -1, 0.04], [1, 1, 1]]}
    motion: {table: [[0, 0, 0, 0], [1.0e-6, 0, 0, -1.0]]}
output:
  frames: 2
  history_interval: 1.0e-7
