# A step changes the CLIK of a bare robot, which has no run: a step gives it one with a path.
lesson: "CLIK of no run"
units: {angle: deg, length: m}
steps:
  - title: "Transpose"
    robot: seed-scara
    clik: {method: transpose}
