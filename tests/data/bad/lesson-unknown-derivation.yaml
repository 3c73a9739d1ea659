lesson: "A derivation step the robot's derivation has not"
steps:
  - title: "The arm"
    robot: planar-2r
    derivation: "A3: joint 3's transform"
