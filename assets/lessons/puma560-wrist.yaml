# The Puma 560's spherical wrist: its three axes meet in one point, so the arm's IK splits into the
# wrist centre's position and the wrist's orientation, with eight branches; where axes 4 and 6 line
# up (q5 = 0) the wrist is singular.
lesson: "The Puma 560's spherical wrist"
description: "The wrist's axes, the wrist centre, the eight IK branches and the wrist singularity"
units: {angle: deg, length: m}
steps:
  - title: "The Puma 560"
    robot: puma560
    q: [20, 40, -140, 30, 50, 0]
    caption: "Six revolute joints: three place the wrist, three turn the tool about one point."

  - title: "The wrist's axes meet"
    q: [20, 40, -140, 30, 50, 0]  # off the wrist singularity of q = 0
    construction: {row: 4}
    caption: "$z_3$ and $z_4$ meet: $a_4 = 0$, and $\\alpha_4 = 90°$ turns one onto the other."

  - title: "Row 5: the wrist centre"
    q: [20, 40, -140, 30, 50, 0]  # off the wrist singularity of q = 0
    construction: {row: 5}
    caption: "$z_4$ and $z_5$ meet in the same point, the wrist centre $p_w$: the position needs only joints 1 to 3."

  - title: "The wrist centre from the target"
    q: [20, 40, -140, 30, 50, 0]  # off the wrist singularity of q = 0
    derivation: "IK: the wrist centre p_w = p + R w_t, and its squared distance from the shoulder"
    caption: "$p_w = p + R\\, w_t$: back from the tool along its own axes to the wrist centre."

  - title: "Eight branches"
    q: [20, 40, -140, 30, 50, 0]  # off the wrist singularity of q = 0
    derivation: "IK: the branches"
    caption: "Elbow, shoulder and wrist each give two signs $\\sigma$: eight solutions for one target."
    notes: "The Jog panel's Cartesian target lists the eight and which are within the limits."
    task: {branch: [0.7584, 0.1164, 0.1826], prompt: "Predict: which of the eight does the jog take to the tool's position here?"}

  - title: "The wrist singularity"
    q: [20, 40, -140, 30, 0, 0]
    display: {show: [ellipsoid]}
    caption: "At $q_5 = 0$ the axes of joints 4 and 6 line up: $\\det J$ has a factor $\\sin q_5$, and only $q_4 + q_6$ is defined."

  - title: "A line with the tool held down"
    scene: puma560-line
    plot: joints
    caption: "CLIK on the full pose: the wrist keeps the tool pointing down along the line."
