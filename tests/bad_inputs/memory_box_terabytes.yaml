# bad input: a 1200^3 box (2.5 TiB by the estimate) (issue 14, defect 3)
# line: 18
# key: bodies.0.mesh
# message: the model needs about 2.53 TiB (this body: 1728000000 hex8 elements and 1732323601 nodes, 2.11 TiB), more than this machine's memory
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
      cells: [1200, 1200, 1200]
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
output:
  frames: 2
  history_interval: 1.0e-7
