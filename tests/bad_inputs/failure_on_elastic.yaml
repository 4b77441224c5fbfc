# bad input: failure on an elastic material (issue 16)
# line: 14
# key: materials.steel.failure
# message: not a key of model 'elastic' (it is a key of j2_plasticity, johnson_cook; elastic takes: density, young, poisson, formulation, erosion)
end_time: 1.0e-6
materials:
  al:
    model: j2_plasticity
    yield: 300.0e6
    density: 2700
    young: 70.0e9
    poisson: 0.3
    failure: {model: plastic_strain, value: 0.3}
  steel: {model: elastic, density: 7800, young: 200.0e9, poisson: 0.3, failure: {model: plastic_strain, value: 0.3}}
bodies:
  - name: plate
    type: deformable
    material: al
    mesh: {generate: box, size: [0.01, 0.01, 0.002], cells: [4, 4, 2], origin: [0, 0, -0.002]}
    element: hex8
  - name: punch
    type: deformable
    material: steel
    mesh: {generate: box, size: [0.004, 0.004, 0.004], cells: [2, 2, 2], origin: [0.003, 0.003, 1.0e-6]}
    element: hex8
    initial_velocity: [0, 0, -100.0]
contacts:
  - pair: [punch, plate]
    friction: 0.0
output:
  frames: 2
  history_interval: 1.0e-7
