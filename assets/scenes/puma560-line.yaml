# A Puma 560 draws a straight line with its tool held pointing down: CLIK on the full pose
# (position and orientation: the orientation error is the rotation vector of R_d R^T, README.md),
# textbook pseudo-inverse with K = 500/s. Starts on the path: the closed-form branch facing P0, elbow
# up (q3 near -180 deg), its wrist flipped because q4 = 180 deg is beyond the limit of 170 deg.
name: puma560-line
description: "Puma 560: a 0.4 m line with the tool held pointing down, pseudo-inverse CLIK on the full pose, K = 500/s"
robot: puma560
units: {angle: deg, length: m}
initial: {from: path-start, branch: "shoulder right, elbow up, wrist flip"}
path:
  waypoints: [[0.45, -0.2, 0.3], [0.45, 0.2, 0.3]]
  rpy: [[180, 0, 0], [180, 0, 0]]
  segments:
    - {type: line, duration: 5, timing: quintic}
clik: {method: pseudo-inverse, dt: 0.001, gain: 500, task: [x, y, z, rx, ry, rz]}
display: {time: 2.5, show: [link-frames], hide: [labels]}
