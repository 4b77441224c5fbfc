# Rubber: Mooney-Rivlin and Ogden blocks pressed, then sheared slowly, on a
# rigid plane (a seed example of issue 13): the scene rubber_block.yaml
# (press by motion: {table}, then shear), swept over the material and mu.
# The shear force against displacement is drawn by plot_seeds.py rubber;
# the blocking load is the largest shear force of each run.
# Regenerate (about 20 s): ./demos/seeds/regenerate.sh rubber
scene: rubber_block.yaml
out: rubber
parallel: 2
set:
  output.frames: 0
vary:
  bodies.0.material: [mooney, ogden]
  contacts.0.friction: [0.2, 0.4, 0.6, 0.8]
metrics:
  blocking_load: {column: block~ground.ft, measure: max}
  normal_force_end: {column: block~ground.fn, measure: end}
  friction: {column: friction_dissipation, measure: end}
charts:
  - {x: contacts.0.friction, y: blocking_load, series: bodies.0.material}
