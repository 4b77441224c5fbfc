# bad input: a box 10 000 km from the origin (issue 14, defect 9)
# line: 22
# key: bodies.0.mesh.origin.0
# message: must be in [-1e+06, 1e+06] m (within 1000 km of the origin), got 1.0e7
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
      origin: [1.0e7, 0, 1.0e-7]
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
output:
  frames: 2
  history_interval: 1.0e-7
