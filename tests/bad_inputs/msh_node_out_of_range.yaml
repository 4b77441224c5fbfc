# bad input: an element using a node that is not there
# line: 18
# key: bodies.0.mesh
# message: bad_node.msh: Gmsh element 1 uses node 9, which $Nodes does not define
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
      file: meshes/bad_node.msh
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
