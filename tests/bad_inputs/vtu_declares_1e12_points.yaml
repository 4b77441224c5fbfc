# bad input: a .vtu declaring 1e12 points (exit 134 before) (issue 14, defect 3)
# line: 18
# key: bodies.0.mesh
# message: huge_points.vtu: the model needs about 760 TiB (this body: 1 hex8 element and 1000000000000 nodes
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
      file: meshes/huge_points.vtu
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
