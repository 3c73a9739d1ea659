name: bad-scene-long-ets
robot: robot-long-ets.yaml
units: {angle: deg, length: m}
path:
  waypoints: [[0.4, 0, 0], [0.45, 0, 0]]
  segments:
    - {type: line, duration: 1}
