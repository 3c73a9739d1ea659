# Textbook CLIK on the seed path from the IK solution at P0 (elbow q2 < 0): tracks to ~1e-7 m.
name: seed-inverse-ik-start
description: "Seed path from IK at P0, pseudo-inverse CLIK with K = 500/s"
robot: seed-scara
units: {angle: deg, length: m}
initial: {from: path-start, elbow: negative}
path:
  # P0 .. P4 of the seed report (ch. 4), 10 s per segment, the last a semicircle in the horizontal
  # plane through (0.95, 0.25) with z rising linearly (ERRATA 15).
  waypoints: [[0.6, 0.5, 0.5], [0.7, 0.5, 0.6], [0.7, 0.4, 0.7], [0.85, 0.35, 0.8], [0.85, 0.15, 0.9]]
  segments:
    - {type: line, duration: 10, timing: linear}
    - {type: line, duration: 10, timing: linear}
    - {type: line, duration: 10, timing: linear}
    - {type: semicircle, duration: 10, timing: linear, axis: [0, 0, 1], direction: clockwise}
clik: {method: pseudo-inverse, dt: 0.001, gain: 500, task: [x, y, z]}
display: {time: 20, show: [workspace]}
