# Spiral motion of a deformable semi-cylinder on a rigid parabolic cylinder
# (a seed example of issue 13): large frictional sliding over a curved
# analytic surface. The semi-cylinder (R = 10 mm, 20 mm long along y, flat
# face up at z = 0; semi_cylinder.vtk, made by semi_cylinder_mesh.py) lies
# along the trough y' = (k / 2) x'^2 (k = 20 1/m, 50 mm radius at the
# vertex, generator y). Its flat top is driven along a spiral: turned about
# the vertical axis through the top's centre at 10 rad/s while that axis
# moves at (0, 0.1, -0.02) m/s: it presses 1 mm into the trough and slides
# 5 mm along it while turning 0.5 rad, mu = 0.3. Soft elastic (E = 10 MPa):
# the drive is far below the wave speed (116 m/s), a slow sliding.
# Regenerate: ./demos/seeds/regenerate.sh spiral
title: spiral motion of a semi-cylinder on a parabolic trough
end_time: 0.05
materials:
  soft: {model: elastic, density: 1000, young: 1.0e7, poisson: 0.3}
bodies:
  - name: half
    type: deformable
    material: soft
    mesh: {file: semi_cylinder.vtk}
    element: hex8
    hourglass: {model: stiffness, coefficient: 0.05}
  - name: trough
    type: surface
    shape: {parabolic_cylinder: {point: [0, 0.01, -0.01001], axis: [0, 1, 0], normal: [0, 0, 1], curvature: 20.0}}
contacts:
  - {pair: [half, trough], method: bipotential, friction: 0.3}
boundary_conditions:
  - nodes: {body: half, box: [[-1, -1, 0], [1, 1, 1]]}
    motion: {rotation: {point: [0, 0.01, 0], axis: [0, 0, 1], angular_velocity: 10.0}}
    velocity: [0, 0.1, -0.02]
output:
  dir: out/spiral
  frames: 25
  fields: [displacement, velocity, stress, von_mises, contact_force]
  history_interval: 5.0e-4
  probes:
    - {pair: [half, trough], quantity: normal_force}
    - {pair: [half, trough], quantity: tangential_force}
    - {body: half, quantity: position}
