# The course's arm draws a circle within its reach, by pseudo-inverse CLIK on x and y.
name: arm-circle
description: "The course's two-link arm on a circle"
robot: ../robots/arm.yaml
units: {angle: deg, length: m}
initial: {from: path-start}
path:
  waypoints: [[0.75, 0, 0], [0.75, 0, 0]]
  segments:
    - {type: circle, centre: [0.6, 0, 0], axis: [0, 0, 1], turns: 1, duration: 4, timing: quintic}
clik: {method: pseudo-inverse, dt: 0.001, gain: 500, task: [x, y]}
display: {time: 2, camera: top}
