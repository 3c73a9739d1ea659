lesson: "A q beyond a joint's limits"
units: {angle: deg, length: m}
steps:
  - title: "The arm"
    robot: seed-scara
    q: [0, 60, 0.5, 0]
