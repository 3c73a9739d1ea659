# The Stanford arm reaches out along a line by sliding its prismatic joint d3 (from about 0.40 m
# to 1.02 m), then swings 45 deg about the base at full reach, tool held pointing down.
name: stanford-reach
description: "Stanford arm: a reach out by its prismatic joint and a swing about the base, pseudo-inverse CLIK on the full pose"
robot: stanford
units: {angle: deg, length: m}
initial: {from: path-start, branch: "shoulder left, extended, wrist flip"}
path:
  waypoints: [[0.35, 0.2, 0.05], [1.0, 0.2, 0.05], [0.5656854249492381, 0.8485281374238571, 0.05]]
  rpy: [[180, 0, 0], [180, 0, 0], [180, 0, 45]]
  segments:
    - {type: line, duration: 5, timing: quintic}
    - {type: centre-arc, centre: [0, 0, 0.05], axis: [0, 0, 1], angle: 45, duration: 5, timing: quintic}
clik: {method: pseudo-inverse, dt: 0.001, gain: 500, task: [x, y, z, rx, ry, rz]}
display: {time: 5, show: [link-frames], hide: [labels]}
