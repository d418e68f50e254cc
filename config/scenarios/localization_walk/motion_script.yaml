# Scenario "localization_walk" (tests/integration/localization_test.py): each robot walks
# 0.6 m out of its goal, then a 1.5 m x 0.9 m loop in its own half four times (forward
# 0.2 m/s, left turns of 90 deg), its head scanning, for two minutes, while the game
# stays in its initial phase.
steps:
  - {at: 0.0, body: stand, head: ellipse}
  - {at: 1.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 4.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 12.0, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 14.0, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 18.5, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 20.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 28.0, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 30.0, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 34.5, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 36.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 44.0, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 46.0, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 50.5, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 52.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 60.0, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 62.0, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 66.5, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 68.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 76.0, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 78.0, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 82.5, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 84.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 92.0, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 94.0, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 98.5, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 100.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 108.0, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 110.0, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 114.5, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 116.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 124.0, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 126.0, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 130.5, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 132.5, body: stand, head: ellipse}
