# bad input: a rigid ball of density 1e12 (issue 14, defect 9)
# line: 16
# key: materials.steel.density
# message: must be in [0.001, 1e+08] kg/m^3 (from below any gas to 1e8), got 1.0e12
end_time: 1.0e-6
time_step:
  cfl: 0.9
materials:
  al:
    model: elastic
    density: 2700
    young: 70.0e9
    poisson: 0.3
  steel:
    model: rigid
    density: 1.0e12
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
  - name: ball
    type: rigid
    material: steel
    shape:
      sphere:
        center: [0.5, 0, 0.5]
        radius: 0.01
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
