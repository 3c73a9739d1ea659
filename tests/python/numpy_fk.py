"""Forward kinematics in plain NumPy, straight from a robot's D-H table: the independent reference
for the module's numbers and the speed peer of its batch calls (tests/bench/python_bench.py)."""

import numpy as np


def dh_fk(robot, Q):
    """base_T_tool for each row of Q (N, n): base @ A_1(q_1) ... A_n(q_n) @ tool, (N, 4, 4).

    Standard rows: A = Rz(theta) Tz(d) Tx(a) Rx(alpha); modified: Rx(alpha) Tx(a) Rz(theta) Tz(d).
    The joint variable adds to theta (revolute) or d (prismatic)."""
    Q = np.atleast_2d(np.asarray(Q, dtype=float))
    N = Q.shape[0]
    T = np.broadcast_to(robot.base, (N, 4, 4)).copy()
    modified = robot.dh_convention == "modified"
    for i, ((a, alpha, d, theta), kind) in enumerate(zip(robot.dh, robot.joint_types)):
        th = theta + (Q[:, i] if kind == "revolute" else np.zeros(N))
        dd = d + (Q[:, i] if kind == "prismatic" else np.zeros(N))
        ct, st, ca, sa = np.cos(th), np.sin(th), np.cos(alpha), np.sin(alpha)
        A = np.zeros((N, 4, 4))
        if modified:
            A[:, 0] = np.stack([ct, -st, np.zeros(N), np.full(N, a)], axis=1)
            A[:, 1] = np.stack([st * ca, ct * ca, np.full(N, -sa), -sa * dd], axis=1)
            A[:, 2] = np.stack([st * sa, ct * sa, np.full(N, ca), ca * dd], axis=1)
        else:
            A[:, 0] = np.stack([ct, -st * ca, st * sa, a * ct], axis=1)
            A[:, 1] = np.stack([st, ct * ca, -ct * sa, a * st], axis=1)
            A[:, 2] = np.stack([np.zeros(N), np.full(N, sa), np.full(N, ca), dd], axis=1)
        A[:, 3, 3] = 1.0
        T = T @ A
    return T @ robot.tool
