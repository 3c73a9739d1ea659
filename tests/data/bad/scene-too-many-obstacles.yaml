name: bad-scene
robot: seed-scara
units: {angle: deg, length: m}
initial: {from: path-start, elbow: negative}
path:
  waypoints: [[0.6, 0.5, 0.5], [0.7, 0.5, 0.6]]
  segments:
    - {type: line, duration: 10, timing: quintic}
clik: {dt: 0.001, gain: 500}
obstacles:
  - {centre: [0, 0, 0], radius: 0.1}
  - {centre: [0, 0, 1], radius: 0.1}
  - {centre: [0, 0, 2], radius: 0.1}
  - {centre: [0, 0, 3], radius: 0.1}
  - {centre: [0, 0, 4], radius: 0.1}
  - {centre: [0, 0, 5], radius: 0.1}
  - {centre: [0, 0, 6], radius: 0.1}
  - {centre: [0, 0, 7], radius: 0.1}
  - {centre: [0, 0, 8], radius: 0.1}
  - {centre: [0, 0, 9], radius: 0.1}
  - {centre: [0, 0, 10], radius: 0.1}
  - {centre: [0, 0, 11], radius: 0.1}
  - {centre: [0, 0, 12], radius: 0.1}
  - {centre: [0, 0, 13], radius: 0.1}
  - {centre: [0, 0, 14], radius: 0.1}
  - {centre: [0, 0, 15], radius: 0.1}
  - {centre: [0, 0, 16], radius: 0.1}
  - {centre: [0, 0, 17], radius: 0.1}
  - {centre: [0, 0, 18], radius: 0.1}
  - {centre: [0, 0, 19], radius: 0.1}
  - {centre: [0, 0, 20], radius: 0.1}
  - {centre: [0, 0, 21], radius: 0.1}
  - {centre: [0, 0, 22], radius: 0.1}
  - {centre: [0, 0, 23], radius: 0.1}
  - {centre: [0, 0, 24], radius: 0.1}
  - {centre: [0, 0, 25], radius: 0.1}
  - {centre: [0, 0, 26], radius: 0.1}
  - {centre: [0, 0, 27], radius: 0.1}
  - {centre: [0, 0, 28], radius: 0.1}
  - {centre: [0, 0, 29], radius: 0.1}
  - {centre: [0, 0, 30], radius: 0.1}
  - {centre: [0, 0, 31], radius: 0.1}
  - {centre: [0, 0, 32], radius: 0.1}
