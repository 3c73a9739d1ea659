# A path whose middle passes too close to the SCARA's shoulder (r < 0.707 m, ERRATA 13): the
# views show that stretch in the warning colour, and CLIK (damped least squares) what it does there.
name: infeasible-line
description: "A line through the unreachable core of the seed SCARA's workspace"
robot: seed-scara
units: {angle: deg, length: m}
initial: {from: path-start, elbow: negative}
path:
  waypoints: [[0.9, -0.3, 0.5], [0.1, 0.9, 0.6]]
  segments:
    - {type: line, duration: 10, timing: quintic}
clik: {method: damped-least-squares, damping: 0.05, dt: 0.001, gain: 100, task: [x, y, z]}
display: {time: 10, camera: top}
