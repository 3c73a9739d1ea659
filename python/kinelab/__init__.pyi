# Type stubs for kinelab (the compiled kinelab._kinelab). Units: rad and m; poses (4, 4) in the base frame.
from typing import Iterator, Optional, Sequence

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike

class IkSolution:
    @property
    def q(self) -> npt.NDArray[np.float64]:
        """The joint values (rad for revolute joints, m for prismatic)."""
    @property
    def within_limits(self) -> bool:
        """Whether q keeps every joint limit."""
    @property
    def branch(self) -> str:
        """The branch's name, e.g. 'q2 < 0 elbow'; 'numerical' for the numerical solver's."""
    @property
    def numerical(self) -> bool:
        """True when the arm has no closed form and the numerical solver found q."""

class IkResult:
    """Every IK solution for a target, those within the joint limits first; empty, with .reason, when none."""
    @property
    def solutions(self) -> list[IkSolution]: ...
    @property
    def status(self) -> str:
        """'solved', 'outside joint limits', 'out of reach', 'not converged' or 'not applicable'."""
    @property
    def reason(self) -> str:
        """Why there is no solution within the limits; '' when solved."""
    @property
    def singularity(self) -> str:
        """What a singular pose means for the branches; '' when the pose is not singular."""
    def __len__(self) -> int: ...
    def __bool__(self) -> bool: ...
    def __getitem__(self, index: int) -> IkSolution: ...
    def __iter__(self) -> Iterator[IkSolution]: ...

class Robot:
    """A serial robot: a preset's name (kinelab.presets()), a robot file (YAML) or a URDF file."""
    def __init__(self, name_or_path: str, tip: Optional[str] = None) -> None:
        """Raises FileNotFoundError for a file that is not there, ValueError for one that is wrong."""
    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def n(self) -> int:
        """The number of joints."""
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def joint_types(self) -> list[str]: ...
    @property
    def limits(self) -> npt.NDArray[np.float64]:
        """(n, 2): each joint's [lower, upper], rad or m."""
    @property
    def dh(self) -> Optional[npt.NDArray[np.float64]]:
        """(n, 4): [a (m), alpha (rad), d (m), theta (rad)] per joint; None without a D-H table."""
    @property
    def dh_convention(self) -> Optional[str]:
        """'standard' or 'modified'; None without a D-H table."""
    @property
    def base(self) -> npt.NDArray[np.float64]:
        """Frame 0 in the base frame, (4, 4)."""
    @property
    def tool(self) -> npt.NDArray[np.float64]:
        """The tool frame in the flange's frame, (4, 4)."""
    def fk(self, q: ArrayLike, threads: int = 0) -> npt.NDArray[np.float64]:
        """base_T_tool(q), (4, 4), m; q (n,) in rad and m. q of shape (N, n) gives (N, 4, 4), with the GIL released."""
    def jacobian(self, q: ArrayLike, threads: int = 0) -> npt.NDArray[np.float64]:
        """The geometric Jacobian in the base frame, (6, n): vx, vy, vz, wx, wy, wz per unit joint rate; (N, 6, n) for (N, n)."""
    def ik(self, T: ArrayLike) -> IkResult:
        """Every IK solution for the tool pose T ((4, 4), base frame, m)."""
    def workspace(self, n: int = 100000, seed: int = 1, threads: int = 0) -> npt.NDArray[np.float32]:
        """Tool points of n seeded random configurations within the joint limits, (n, 3) float32, m."""
    @staticmethod
    def from_dh(
        rows: ArrayLike,
        convention: str = "standard",
        joint_types: Optional[Sequence[str]] = None,
        limits: Optional[ArrayLike] = None,
        name: str = "from_dh",
    ) -> "Robot":
        """A robot from rows (n, 4) of [a (m), alpha (rad), d (m), theta (rad)]."""

def presets() -> list[str]:
    """The built-in robots' names."""
