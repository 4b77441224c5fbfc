# Is the dissipated energy monotone in the friction coefficient? (a seed
# example of REFERENCES.md): the plate impact of ../plate/plate.yaml (41 x
# 80 quad4, plane strain, velocity (10, -17.32) m/s, 200 us, bi-potential)
# swept over mu from 0 to 1 in steps of 0.05. Nothing is tuned: the scene
# is the demo's, only the friction varies. Regenerate (about 1 min):
#   ./build/release/engine/impact study demos/seeds/plate_mu.yaml
scene: ../plate/plate.yaml
out: plate_mu
parallel: 2
set:
  output.frames: 0
vary:
  contacts.0.friction: [0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5,
                        0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95, 1.0]
metrics:
  friction: {column: friction_dissipation, measure: end}
  rebound_vy: {column: plate.vy, measure: end}
  vx: {column: plate.vx, measure: end}
  spin: {column: plate.wz, measure: end}
  kinetic_end: {column: kinetic, measure: end}
charts:
  - {x: contacts.0.friction, y: friction}
  - {x: contacts.0.friction, y: rebound_vy}
  - {x: contacts.0.friction, y: spin}
