"""Kinelab in Python: the same kinematics library as the app, bound with pybind11.

Units are SI throughout: joint values in rad (revolute) or m (prismatic), lengths in m, poses as
(4, 4) homogeneous transforms in the robot's base frame. Arrays are row-major NumPy arrays.

    >>> import kinelab
    >>> robot = kinelab.Robot("seed-scara")
    >>> robot.fk([0.0, 0.0, 0.5, 0.0])[:3, 3]
    array([1. , 0. , 0.5])
"""

from ._kinelab import ClikRun, IkResult, IkSolution, Image, Robot, Scene, Svg, presets, scenes
from .derivation import Derivation


def derive(self, keep=None, description=None, convention=None, abbreviate=False):
    """The robot's kinematics multiplied out symbolically in its joint variables (Kinelab's own
    computer algebra, as `kinelab derive --what all`): a Derivation with the tool pose T, each
    joint's A_i and T_0^i (frames), the geometric Jacobian and its determinant, the analytical
    Jacobians and the closed-form IK. SymPy matrices where SymPy can be imported; the expression
    strings (.strings) and LaTeX (.latex, shown by Jupyter) either way.

    keep: parameter names kept as symbols (['a1', 'a2'], D-H a and alpha numbered by row), or 'all';
    the others are the robot's numbers. description: 'dh', 'ets' or 'screws' (default the robot's
    own); convention: 'standard' or 'modified' for a D-H description. abbreviate: c12 for
    cos(q1 + q2) in .text and .latex. Raises ValueError naming a parameter the description lacks,
    TypeError for a keep that is not names.
    """
    return Derivation(self.name, self._derive(keep, description, convention, abbreviate))


Robot.derive = derive
del derive  # a method of Robot, not a function of the package

__all__ = ["ClikRun", "Derivation", "IkResult", "IkSolution", "Image", "Robot", "Scene", "Svg", "presets", "scenes"]
