# bad input: a negative bulk sound speed (issue 14, defect 9)
# line: 15
# key: materials.al.eos.c0
# message: must be in (0, 100000] m/s (the fastest, diamond's, is 12 km/s), got -5350
end_time: 1.0e-6
time_step:
  cfl: 0.9
materials:
  al:
    model: j2_plasticity
    yield: 300.0e6
    density: 2700
    young: 70.0e9
    poisson: 0.3
    eos: {model: mie_gruneisen, c0: -5350, s: 1.34, gamma0: 2.0}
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
