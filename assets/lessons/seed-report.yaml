# The seed report as a lesson, in its own order: forward kinematics, IK and its branches, Euler
# angles and the ZYZ singularity, the workspace, the Jacobians, the path and its timing, CLIK with
# the inverse and the transpose, and the tasks the null space serves. Where the report is wrong
# (shared/seed/ERRATA.md) the step shows what it printed beside the fix.
lesson: "The seed report: a SCARA from its table to CLIK"
description: "The report's SCARA, chapter by chapter, with its known mistakes beside the fixes"
units: {angle: deg, length: m}
steps:
  - title: "The report's SCARA"
    robot: seed-scara
    q: [30, -60, 0.5, 0]
    caption: |
      Two revolute joints in the plane, a slide $d_3$ that lifts the tool ($z = d_3$) and the tool's
      turn $q_4$: $a_1 = a_2 = 0.5$ m. Jog it: the arm stays live in every step.
    notes: "Joint 2's range is [-90, 45] deg, so only the elbow q2 < 0 reaches the path (ERRATA 5)."
    task: {reach: [0.7, 0.4, 0.7], within: 0.005, prompt: "Jog the tool to the path's first point, (0.7, 0.4, 0.7) m"}

  - title: "Forward kinematics by D-H: row 1"
    construction: {row: 1}
    derivation: "A1: joint 1's transform"
    caption: |
      Each row of the table is one transform: $A_i = R_z(\theta_i)\, T_z(d_i)\, T_x(a_i)\, R_x(\alpha_i)$.
      Its axes $z_0$ and $z_1$ are parallel, so the normal through $O_0$ is chosen.
    notes: "PageDown steps the lesson; in the Robot panel the construction steps row by row (D, M keys when no lesson)."
    task: {dh_row: 2, prompt: "Write row 2 of the table: a, alpha, d and theta"}

  - title: "The transform product"
    derivation: "A1 ... A4: frame 4 in frame 0"
    caption: |
      Frame 4 is the product of the rows, $T_0^4 = A_1 A_2 A_3 A_4$; the tool turns it to point down, $T = T_0^4 R_x(\pi)$.
      The report's eq. 1.6 has a reflection for the tool ($\det = -1$, ERRATA 1), not a turn.

  - title: "The same pose by screws"
    derivation: {step: "T: the tool pose", as: screws}
    caption: |
      The product of exponentials gives the same pose: $T = e^{[S_1] q_1} e^{[S_2] q_2} e^{[S_3] q_3} e^{[S_4] q_4} M$.

  - title: "Both conventions"
    construction: {convention: both}
    caption: "The standard and the modified (Craig) tables of the same arm: $a$ and $\\alpha$ move one row down."

  - title: "IK: two elbows"
    q: [40, -70, 0.6, 20]
    derivation: "IK: the branches"
    caption: |
      $c_2 = \frac{p_x^2 + p_y^2 - a_1^2 - a_2^2}{2 a_1 a_2}$ and $s_2 = \pm\sqrt{1 - c_2^2}$: two elbows.
      The report gives one and uses $\tan^{-1}$ of a ratio; atan2 keeps the quadrant (ERRATA 5).
    notes: "The Jog panel's Cartesian target lists both branches and which stays within the limits."
    task: {branch: [0.875, -0.235, 0.5], prompt: "Predict: which elbow does the jog take to (0.875, -0.235, 0.5) m?"}

  - title: "IK as the report printed it"
    derivation: "Fig. 1.16, the toolbox's printout"
    caption: "The toolbox's $d_3 = 1 - p_z$ is another robot (ERRATA 3), and its $\\theta_1$ lacks the term $-\\operatorname{atan2}(a_2 s_2, a_1 + a_2 c_2)$."

  - title: "Euler angles: the ZYZ singularity"
    derivation: "J_A (ZYZ): undefined everywhere"
    caption: |
      The tool points down, $R_{33} = -1$, so ZYZ's $\theta = \pi$: only $\varphi - \psi$ is defined (ERRATA 6 and 8).
      It is the tool's one turn about the vertical, and turns at $\dot{q}_1 + \dot{q}_2 + \dot{q}_4$.

  - title: "The workspace"
    scene: seed-inverse
    display: {camera: top, show: [workspace]}
    caption: |
      With $-90° \leq q_2 \leq 45°$ the reach is $0.707 \leq r \leq 1$ m, and $-90° \leq q_1 \leq 90°$ cuts the annulus to a sector (ERRATA 13).
    task: {number: 0.293, within: 0.01, prompt: "How wide is the annulus, from its inner to its outer edge, in m (within 1 cm)?"}

  - title: "The geometric Jacobian"
    robot: seed-scara
    q: [30, -60, 0.5, 0]
    derivation: "J: the geometric Jacobian in the base frame (rows vx vy vz wx wy wz)"
    caption: "Column $i$ is $z_{i-1} \\times (p - p_{i-1})$ over $z_{i-1}$ for a revolute joint, $z_{i-1}$ over 0 for the slide."

  - title: "Eq. 3.22 as printed"
    derivation: "The report's eq. 3.22, as printed"
    caption: "Five rows where the Jacobian has six, and a last row $[0\\ 0\\ 0\\ 1]$ where $\\omega_z$ is $[1\\ 1\\ 0\\ 1]$."

  - title: "A singular pose"
    q: [30, 0, 0.5, 0]
    display: {show: [ellipsoid]}
    caption: "Stretched out, $q_2 = 0$: the first two columns' x-y parts are parallel, and the ellipsoid flattens to a disc: no speed along the arm."

  - title: "The path and its timing"
    scene: seed-inverse-ik-start
    display: {time: 35}
    plot: joints
    caption: "Three lines and a semicircle, 10 s each; the semicircle lies in the horizontal plane and $z$ rises along it (ERRATA 15)."

  - title: "The seed's start, as written"
    scene: seed-as-written
    plot: error
    caption: "The report's CLIK: $\\dot{q} = J^{+} e$, a gain of 1/s and no feed-forward, so it lags the path (ERRATA 9)."

  - title: "CLIK with the inverse"
    scene: seed-inverse-ik-start
    plot: error
    caption: "The textbook scheme: $\\dot{q} = J^{+}(\\dot{x}_d + K e)$, $K = 500$/s, started on the path."

  - title: "CLIK with the transpose"
    scene: seed-inverse-ik-start   # the same run, its CLIK changed: what the scene seed-transpose holds
    clik: {method: transpose}
    display: {hide: [workspace]}
    plot: error
    caption: "$\\dot{q} = J^{T} K e$: no inverse, and an error that stays."

  - title: "The transpose with a tenth of the gain"
    clik: {method: transpose, gain: 50}
    display: {hide: [workspace]}
    plot: error
    caption: "$K = 50$/s: the error that stays is about ten times larger (at most 25 mm, against 2.8 mm at $K = 500$/s): it falls as $1/K$."

  - title: "A relaxed component"
    scene: seed-relax-phi
    plot: error
    caption: "Relaxing a component drops its row from $J$ and $e$; zeroing a column of $J$ does not (ERRATA 11)."

  - title: "Joint limits in the null space"
    scene: seed-relax-z-joint-limits
    plot: joints
    caption: "$\\dot{q} = J^{+}(\\dot{x}_d + K e) + (I - J^{+} J)\\, \\dot{q}_0$ with $\\dot{q}_0 = k_0$ times the gradient of $w$, minus the squared distance from the joints' mid-ranges: the joints kept off their limits."

  - title: "An obstacle"
    scene: seed-obstacle
    display: {show: [obstacles]}
    plot: clearance
    caption: "The sphere holds the whole path (ERRATA 12): as a null-space objective it lessens how deep the arm sits in it, giving up $z$ to do so."
