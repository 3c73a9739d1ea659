lesson: "A caption whose maths does not read"
steps:
  - title: "The arm"
    robot: seed-scara
    caption: "The product $T_0^4 = \\prod A_i$"
