# Ballistic curve of ../perforation/sphere_plate.yaml (a rigid steel sphere,
# R 3 mm, 0.888 g, onto a clamped 30 x 30 x 2 mm 2024-T351 plate, Johnson-Cook
# flow and damage, erosion): the sphere's final vz (m/s, negative = through
# the plate, downwards; positive = rebounded) against the impact speed, nine
# speeds from 150 to 500 m/s, crossed with four meshes of the plate, 2, 3,
# 4 and 5 hex8 through the 2 mm thickness (1, 0.67, 0.5 and 0.4 mm cubes:
# 1,800, 6,075, 14,400 and 28,125 elements). 100 us a run: long enough for the slow
# perforations near the limit to leave the plate (the 400 m/s demo is done
# by 17 us). Fit of Recht-Ipson per mesh: perforation_fit.py.
# parallel: 1 (two cores, each run takes both threads).
# Regenerate (36 runs, 11-14 min of run wall time on 2 cores, three quarters of it
# the finest mesh; README.md):
#   nice -n 19 impact study demos/studies/perforation_ballistic.yaml
#   /usr/bin/python3 demos/studies/perforation_fit.py demos/studies/perforation_ballistic
scene: ../perforation/sphere_plate.yaml
out: perforation_ballistic
parallel: 1
set:
  output.frames: 0
  end_time: 100.0e-6
vary:
  bodies.0.mesh.cells: [[30, 30, 2], [45, 45, 3], [60, 60, 4], [75, 75, 5]]
  bodies.1.initial_velocity.2: [-150.0, -190.0, -210.0, -225.0, -240.0, -260.0, -300.0, -400.0, -500.0]
metrics:
  residual: {column: ball.vz, measure: end}
  ball_z: {column: ball.cz, measure: end}
  eroded: {column: plate.eroded, measure: end}
  eroded_energy: {column: plate.eroded_energy, measure: end}
  force_end: {column: ball~plate.fn, measure: end}
charts:
  - {x: bodies.1.initial_velocity.2, y: residual, series: bodies.0.mesh.cells}
  - {x: bodies.1.initial_velocity.2, y: eroded, series: bodies.0.mesh.cells}
  - {x: bodies.1.initial_velocity.2, y: max_abs_energy_error, series: bodies.0.mesh.cells, log_y: true}
