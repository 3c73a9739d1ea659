# The obstacle objective with an empty obstacle list: named at the list.
name: no-obstacles
robot: seed-scara
units: {angle: deg, length: m}
path:
  waypoints: [[0.6, 0.5, 0.5], [0.7, 0.4, 0.6]]
  segments: [{type: line, duration: 4}]
clik: {method: pseudo-inverse, gain: 500, secondary: {objective: obstacle}}
obstacles: []
