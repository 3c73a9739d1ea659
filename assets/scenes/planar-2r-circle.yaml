# A two-link planar arm (1 m links) tracks a circle that passes 5 cm inside its outer reach of 2 m,
# where the arm is nearly stretched and its Jacobian nearly singular. The pseudo-inverse still
# tracks it; planar-2r-circle-dls runs damped least squares on the same path to compare.
name: planar-2r-circle
description: "Planar 2R: a circle passing 5 cm inside the outer singular boundary, pseudo-inverse CLIK"
robot: planar-2r
units: {angle: deg, length: m}
initial: {from: path-start}
path:
  waypoints: [[0.45, 0, 0], [0.45, 0, 0]]
  segments:
    - {type: circle, centre: [1.2, 0, 0], axis: [0, 0, 1], turns: 1, duration: 10, timing: quintic}
clik: {method: pseudo-inverse, dt: 0.001, gain: 500, task: [x, y]}
display: {time: 5, camera: top}
