name: bad-scene
robot: seed-scara
units: {angle: deg, length: m}
initial: {from: path-start, elbow: negative}
path:
  waypoints: [[0.6, 0.5, 0.5], [0.7, 0.5, 0.6], [0.6, 0.5, 0.5]]
  segments:
    - {type: line, duration: 3000}
    - {type: line, duration: 3000}
