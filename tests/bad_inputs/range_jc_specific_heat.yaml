# bad input: specific heat 1e-3 J/(kg K) (issue 14, defect 9)
# line: 17
# key: materials.al.specific_heat
# message: must be in [1, 1e+06] J/(kg K) (real ones are 100 to 14300), got 1.0e-3
end_time: 1.0e-6
time_step:
  cfl: 0.9
materials:
  al:
    model: johnson_cook
    A: 792.0e6
    B: 510.0e6
    n: 0.26
    C: 0.014
    m: 1.03
    melt_temperature: 1793
    specific_heat: 1.0e-3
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
output:
  frames: 2
  history_interval: 1.0e-7
