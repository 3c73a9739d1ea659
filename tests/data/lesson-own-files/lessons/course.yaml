# A lesson of a course's own, on its own robot and scene in the folders beside this one.
lesson: "A course's own arm"
units: {angle: deg, length: m}
steps:
  - title: "The arm"
    robot: ../robots/arm.yaml
    q: [30, 45]
    caption: "Two links, $a_1 = 0.6$ m and $a_2 = 0.4$ m."
  - title: "A circle"
    scene: ../scenes/arm-circle.yaml
    plot: error
    caption: "CLIK keeps the tool on the circle."
