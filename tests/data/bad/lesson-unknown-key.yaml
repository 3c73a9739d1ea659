lesson: "A lesson with a stray key"
steps:
  - title: "The arm"
    robot: seed-scara
    slide: 3
