name: bad-log
robot: robot-64-joints.yaml
units: {angle: deg, length: m}
path:
  waypoints: [[1.0, 0.2, 0.5], [1.0, -0.2, 0.5]]
  segments:
    - {type: line, duration: 40}
clik: {dt: 0.0001, gain: 500}
