# A rigid steel ball (type: rigid with shape: a sphere, R = 5 mm, 4.1 g)
# strikes a clamped aluminium plate at 100 m/s, 30 degrees from the normal,
# with friction 0.2 and backspin: the plate dents (J2), the ball leaves
# spinning differently. The ball's contact surface is the exact sphere, its
# inertia 2/5 M R^2. In ParaView the ball's frames are one point (its
# centre) with a `radius` cell value: Glyph, sphere, scaled by radius.
# Run: ./build/release/engine/impact run demos/rigid/ball_on_plate.yaml --plot
title: Rigid ball on a clamped aluminium plate
end_time: 100.0e-6
materials:
  al: {model: j2_plasticity, density: 2700, young: 70.0e9, poisson: 0.33, yield: 300.0e6, hardening: 500.0e6}
  steel: {model: rigid, density: 7800}
bodies:
  - name: plate
    type: deformable
    material: al
    mesh: {generate: box, size: [0.04, 0.04, 0.004], cells: [32, 32, 4], origin: [-0.02, -0.02, -0.004]}
    element: hex8
  - name: ball
    type: rigid
    material: steel
    shape: {sphere: {center: [0, 0, 0.0050001], radius: 0.005}}
    initial_velocity: [50.0, 0, -86.6]
    initial_angular_velocity: [0, -2000.0, 0]
contacts:
  - {pair: [ball, plate], friction: 0.2}
boundary_conditions:
  - {nodes: {body: plate, group: xmin}, fix: [x, y, z]}
  - {nodes: {body: plate, group: xmax}, fix: [x, y, z]}
  - {nodes: {body: plate, group: ymin}, fix: [x, y, z]}
  - {nodes: {body: plate, group: ymax}, fix: [x, y, z]}
output:
  dir: out/ball_on_plate
  frames: 30
  fields: [displacement, velocity, von_mises, plastic_strain, contact_force]
  history_interval: 5.0e-7
  probes:
    - {body: ball, quantity: velocity}
    - {body: ball, quantity: angular_velocity}
    - {pair: [ball, plate], quantity: normal_force}
    - {pair: [ball, plate], quantity: tangential_force}
