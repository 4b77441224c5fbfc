# bad input: a mesh file that does not exist
# line: 19
# key: bodies.0.mesh.file
# message: meshes/no_such.msh (a relative path is from the scene file's folder)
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
      file: meshes/no_such.msh
    element: hex8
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
