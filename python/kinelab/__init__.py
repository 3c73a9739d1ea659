"""Kinelab in Python: the same kinematics library as the app, bound with pybind11.

Units are SI throughout: joint values in rad (revolute) or m (prismatic), lengths in m, poses as
(4, 4) homogeneous transforms in the robot's base frame. Arrays are row-major NumPy arrays.

    >>> import kinelab
    >>> robot = kinelab.Robot("seed-scara")
    >>> robot.fk([0.0, 0.0, 0.5, 0.0])[:3, 3]
    array([1. , 0. , 0.5])
"""

from ._kinelab import IkResult, IkSolution, Robot, presets

__all__ = ["IkResult", "IkSolution", "Robot", "presets"]
