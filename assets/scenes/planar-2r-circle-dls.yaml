# A two-link planar arm (1 m links) tracks a circle that passes 5 cm inside its outer reach of 2 m,
# where the arm is nearly stretched: damped least squares (lambda = 0.1 m) trades tracking for
# smaller joint rates there, and the error grows near the boundary. Compare planar-2r-circle.
name: planar-2r-circle-dls
description: "Planar 2R: the same circle with damped least squares (lambda = 0.1 m): it lags where the arm stretches"
robot: planar-2r
units: {angle: deg, length: m}
initial: {from: path-start}
path:
  waypoints: [[0.45, 0, 0], [0.45, 0, 0]]
  segments:
    - {type: circle, centre: [1.2, 0, 0], axis: [0, 0, 1], turns: 1, duration: 10, timing: quintic}
clik: {method: damped-least-squares, damping: 0.1, dt: 0.001, gain: 500, task: [x, y]}
display: {time: 5, camera: top}
