name: bad-scene
robot: seed-scara
units: {angle: deg, length: m}
initial: {from: path-start, elbow: negative}
path:
  waypoints: [[0.6, 0.5, 0.5], [0.7, 0.5, 0.6]]
  segments:
    - {type: line, duration: 10, timing: quintic}
clik: {dt: 0.001, gain: 500}
clik: {dt: 0.002}
