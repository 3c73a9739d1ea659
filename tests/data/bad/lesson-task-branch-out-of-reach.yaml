# A branch task whose target no branch within the joint limits reaches: refused by `kinelab lesson`.
lesson: "An elbow too far"
units: {angle: deg, length: m}
steps:
  - title: "Two elbows"
    robot: seed-scara
    q: [0, -30, 0.5, 0]
    task: {branch: [0.6, 0.3, 0.5], prompt: "Which elbow?"}
