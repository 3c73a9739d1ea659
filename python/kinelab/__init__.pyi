# Type stubs for kinelab (the compiled kinelab._kinelab). Units: rad and m; poses (4, 4) in the base frame.
from typing import Any, Iterator, Optional, Sequence, Union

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
    def derive(
        self,
        keep: Union[None, str, Sequence[str]] = None,
        description: Optional[str] = None,
        convention: Optional[str] = None,
        abbreviate: bool = False,
    ) -> "Derivation":
        """The kinematics multiplied out symbolically: T, frames, the Jacobian, its determinant, the IK."""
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

def scenes() -> list[str]:
    """The built-in scenes' names."""

class Derivation:
    """Robot.derive()'s result: SymPy matrices where SymPy can be imported, else the strings."""
    robot_name: str
    strings: dict[str, Any]
    """The JSON `kinelab derive --format json` writes: every entry a string SymPy's sympify reads."""
    text: str
    latex: str
    """The steps' LaTeX (amsmath bmatrix fragments), separated by blank lines."""
    steps: list[dict[str, str]]
    """Each step's title, latex and note, in reading order."""
    sympy_available: bool
    symbols: dict[str, Any]
    variables: list[Any]
    """The joint variables (SymPy symbols, or their names)."""
    parameters: dict[str, float]
    """The parameters kept as symbols, with the robot's values for them (m, rad)."""
    T: Any
    """The tool pose, (4, 4)."""
    frames: list[dict[str, Any]]
    """Per joint: its transform A_i ('A') and T_0^i ('T')."""
    jacobian: Any
    """The geometric Jacobian, (6, n)."""
    determinant: Any
    """The determinant of the Jacobian's square task block; None when it has none."""
    singular: str
    """Where the determinant vanishes, in words."""
    ik: Optional[list[dict[str, Any]]]
    """Each closed-form IK branch's steps and joints as strings; None without a closed form."""
    def _repr_latex_(self) -> str: ...

class ClikRun:
    """A CLIK run: its summary, and its log one read-only float64 array per CSV column."""
    @property
    def columns(self) -> list[str]:
        """t, q1 .., q1_dot .., x_d .., x .., err_x .., err_norm, manipulability (clearance with obstacles)."""
    def __getitem__(self, name: str) -> npt.NDArray[np.float64]:
        """Column `name`, (rows,), a view into the log (SI units: s, rad, m)."""
    def __getattr__(self, name: str) -> npt.NDArray[np.float64]: ...
    def __contains__(self, name: str) -> bool: ...
    def __len__(self) -> int: ...
    @property
    def log(self) -> npt.NDArray[np.float64]:
        """(rows, columns)."""
    @property
    def q(self) -> npt.NDArray[np.float64]:
        """(rows, n): the joints at each step, rad or m."""
    @property
    def settle_time(self) -> float:
        """s"""
    @property
    def max_error(self) -> float:
        """m, after the settle time."""
    @property
    def rms_error(self) -> float:
        """m, after the settle time."""
    @property
    def final_error(self) -> float:
        """m"""
    @property
    def diverged(self) -> bool: ...
    @property
    def stop_reason(self) -> str: ...
    @property
    def warnings(self) -> list[str]: ...
    @property
    def method(self) -> str: ...
    @property
    def description(self) -> str: ...
    def save_csv(self, path: str) -> None: ...

class Image:
    """A rendered frame, shown as PNG by Jupyter."""
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def rgba(self) -> npt.NDArray[np.uint8]:
        """(height, width, 4), rows top to bottom, read-only."""
    def png(self) -> bytes: ...
    def _repr_png_(self) -> bytes: ...
    def save(self, path: str) -> None: ...

class Svg:
    """A plot as SVG, shown by Jupyter."""
    @property
    def text(self) -> str: ...
    def _repr_svg_(self) -> str: ...
    def save(self, path: str) -> None: ...

class Scene:
    """A built-in scene, a scene file, or a bare robot; its run is CLIK along its path."""
    def __init__(self, name_or_path: str, tip: Optional[str] = None) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def robot(self) -> Robot: ...
    @property
    def has_run(self) -> bool: ...
    @property
    def duration(self) -> float:
        """s"""
    @property
    def display_time(self) -> float:
        """s: the moment render() shows when t is not given."""
    @property
    def initial_q(self) -> npt.NDArray[np.float64]: ...
    def with_changes(self, **keys: Any) -> "Scene":
        """The run changed by a scene file's clik, path, initial and obstacles keys (SI units)."""
    def clik(self, **overrides: Any) -> ClikRun:
        """CLIK along the path with the scene file's clik keys as overrides (method, gain, dt, ...)."""
    def render(
        self,
        t: Optional[float] = None,
        size: tuple[int, int] = (1280, 720),
        view: Optional[str] = None,
        q: Optional[ArrayLike] = None,
        show: Sequence[str] = (),
        hide: Sequence[str] = (),
        dark: bool = False,
        msaa: int = 4,
    ) -> Image:
        """The scene headless through EGL; view 'orbit', 'top', 'side' or 'front'."""
    def plot(
        self,
        series: Sequence[str] = ("err_norm",),
        size: tuple[int, int] = (1280, 480),
        log: bool = False,
        fit_from: Optional[float] = None,
        ui_scale: float = 1.0,
        dark: bool = False,
    ) -> Svg:
        """The app's plot of the run's log columns as SVG."""
