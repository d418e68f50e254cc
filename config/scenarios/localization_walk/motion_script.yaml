# Scenario "localization_walk" (tests/integration/localization_test.py): each robot walks
# a 1.5 m x 0.9 m loop in its own half four times (forward 0.2 m/s, left turns of 90 deg),
# its head scanning, for two minutes, while the game stays in its initial phase.
steps:
  - {at: 0.0, body: stand, head: ellipse}
  - {at: 1.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 9.0, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 11.0, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 15.5, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 17.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 25.0, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 27.0, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 31.5, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 33.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 41.0, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 43.0, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 47.5, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 49.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 57.0, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 59.0, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 63.5, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 65.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 73.0, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 75.0, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 79.5, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 81.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 89.0, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 91.0, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 95.5, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 97.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 105.0, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 107.0, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 111.5, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 113.5, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 121.0, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 123.0, body: walk, walk: [0.20, 0.00, 0.000], head: ellipse}
  - {at: 127.5, body: walk, walk: [0.00, 0.00, 0.785], head: ellipse}
  - {at: 129.5, body: stand, head: ellipse}
