# Borvik et al. (2002), blunt 20 mm / 197 g projectile on 12 mm Weldox 460 E
# (../perforation/borvik_blunt.yaml, axisymmetric; README there): the
# projectile's final vy (m/s; negative = through the plate) against the
# impact speed, nine speeds from 185 to 350 m/s, at two plate meshes of
# ../perforation/borvik_mesh.py (square cells of 0.5 and 0.25 mm, 24 and 48
# through the thickness, out to r = 15 mm, graded to the clamp at 250 mm);
# the projectile 60 x 160 quad4 in both (its nodes must be the contact's
# first pass: README, "Engine problems"). Measured ballistic limit 184.5 m/s.
# Regenerate (18 runs, 30-48 min of run wall time on 2 cores: 44-102 s a
# run at 0.5 mm, 97-158 s at 0.25 mm on 2026-12-21; README.md):
#   nice -n 19 impact study demos/studies/perforation_borvik.yaml
#   /usr/bin/python3 demos/studies/perforation_fit.py demos/studies/perforation_borvik \
#       --thickness 0.012 --mesh bodies.0.mesh.file --speed bodies.1.initial_velocity.1 --reference 184.5
scene: ../perforation/borvik_blunt.yaml
out: perforation_borvik
parallel: 1
set:
  output.frames: 0
vary:
  bodies.0.mesh.file: [borvik_plate_050.vtk, borvik_plate_025.vtk]
  bodies.1.initial_velocity.1: [-185.0, -200.0, -225.0, -237.5, -250.0, -262.5, -275.0, -300.0, -350.0]
metrics:
  residual: {column: projectile.vy, measure: end}
  eroded: {column: plate.eroded, measure: end}
  eroded_energy: {column: plate.eroded_energy, measure: end}
  plate_ymin: {column: plate.ymin, measure: end}
  force_end: {column: projectile~plate.fn, measure: end}
  contact_work_min: {column: contact_work, measure: min}
charts:
  - {x: bodies.1.initial_velocity.1, y: residual, series: bodies.0.mesh.file}
  - {x: bodies.1.initial_velocity.1, y: max_abs_energy_error, series: bodies.0.mesh.file, log_y: true}
