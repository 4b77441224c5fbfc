# bad input: a hex8 mesh for a tet4 body
# line: 18
# key: bodies.0.mesh
# message: hex.msh: the file holds hex8 elements but the body's element is tet4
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
      file: meshes/hex.msh
    element: tet4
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
