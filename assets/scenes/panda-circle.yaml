# A Franka Panda draws a full circle with its tool pointing down. Seven joints for six task
# components leave one to spare: the null space pushes the joints toward the middle of their
# ranges (Siciliano eq. 3.55) while the tool tracks the circle. The start is on P0 with the elbow
# swung aside (q1 = 51 deg, q3 = -56 deg, found by numerical IK from such a guess), so the
# self-motion has work to do: watch q1 and q3 head for 0.
name: panda-circle
description: "Panda: a full circle, tool pointing down, pseudo-inverse CLIK on the full pose with the joint-limit objective in the null space"
robot: panda
units: {angle: deg, length: m}
initial: {q: [51.382288534539235, 17.694407648694284, -55.82280888647567, -109.25202747899311, 16.606663287776026, 118.37996295497746, -11.207250635125179]}
path:
  waypoints: [[0.6, 0.0, 0.4], [0.6, 0.0, 0.4]]
  rpy: [[180, 0, 0], [180, 0, 0]]
  segments:
    - {type: circle, centre: [0.45, 0.0, 0.4], axis: [0, 0, 1], turns: 1, duration: 10, timing: quintic}
clik: {method: pseudo-inverse, dt: 0.001, gain: 500, task: [x, y, z, rx, ry, rz], secondary: {objective: joint-limits, k0: 100}}
display: {time: 5, show: [link-frames], hide: [labels]}
