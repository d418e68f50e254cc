# A walk through the motion engine's repertoire (uchile-match --scenario walk_demo):
# forward, sideways, turning, with the head scanning.
steps:
  - {at: 0.0, body: stand}
  - {at: 1.5, body: walk, walk: [0.30, 0.0, 0.0], head: ellipse}
  - {at: 6.0, body: walk, walk: [0.0, 0.15, 0.0], head: look_at, target: [1.0, 0.0, 0.0]}
  - {at: 9.0, body: turn, walk: [0.0, 0.0, 1.57], head: modified_ellipse}
  - {at: 12.0, body: stand, head: angles, angles_deg: [0, 0, 0]}
