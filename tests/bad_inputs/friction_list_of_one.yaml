# bad input: friction [0.1]
# line: 33
# key: contacts.0.friction
# message: expected mu or [mu1, mu2], got a list of 1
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
    friction: [0.1]
output:
  frames: 2
  history_interval: 1.0e-7
