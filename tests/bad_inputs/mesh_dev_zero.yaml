# bad input: mesh.file a link to /dev/zero (read as an empty file) (issue 14, defect 3)
# line: 19
# key: bodies.0.mesh.file
# message: is not a regular file (a device, a pipe or a socket), not a mesh file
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
      file: meshes/zero.msh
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
