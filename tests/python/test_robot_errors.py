"""Bad input becomes a Python exception that carries Kinelab's message (file:line where there is
one); nothing crashes, hangs or returns NaN."""

import math

import numpy as np
import pytest

import kinelab


def test_a_name_that_is_no_preset_names_the_presets():
    with pytest.raises(ValueError, match="seed-scara"):
        kinelab.Robot("no-such-robot")


def test_a_missing_file_is_file_not_found():
    with pytest.raises(FileNotFoundError, match="nowhere/arm.yaml"):
        kinelab.Robot("nowhere/arm.yaml")


def test_a_bad_robot_file_says_file_line_and_key(data):
    with pytest.raises(ValueError, match=r"broken-limits\.yaml:7: joints\[0\]\.limits"):
        kinelab.Robot(data("broken-limits.yaml"))


def test_a_tip_belongs_to_a_urdf():
    with pytest.raises(ValueError, match="not a URDF"):
        kinelab.Robot("seed-scara", tip="tool0")


@pytest.mark.parametrize(
    "q, message",
    [
        ([0.1, 0.2, 0.3], r"q has shape \(3,\); seed-scara takes 4 joint values"),
        (np.zeros((2, 5)), r"q has shape \(2, 5\)"),
        (np.zeros((2, 2, 4)), r"q has shape \(2, 2, 4\)"),
        ([0.1, math.nan, 0.3, 0.0], "q2: joint value is not a finite number"),
        (np.array([[0, 0, 0.5, 0], [0, 0, math.inf, 0]]), "configuration 1, d3: joint value is not a finite number"),
    ],
)
def test_bad_configurations_are_refused_with_the_reason(q, message):
    robot = kinelab.Robot("seed-scara")
    for call in (robot.fk, robot.jacobian):
        with pytest.raises(ValueError, match=message):
            call(q)


def test_what_is_not_numbers_is_a_type_error():
    robot = kinelab.Robot("seed-scara")
    for q in (["a", "b", "c", "d"], None, {"q1": 0}):
        with pytest.raises(TypeError, match="q must be numbers"):
            robot.fk(q)


@pytest.mark.parametrize(
    "T, message",
    [
        (np.eye(3), r"T has shape \(3, 3\)"),
        (np.full((4, 4), math.nan), r"T\[0, 0\] is not a finite number"),
        (np.diag([2.0, 1.0, 1.0, 1.0]), "not a rotation"),
        (np.vstack([np.eye(4)[:3], [1, 0, 0, 1]]), "last row"),
    ],
)
def test_a_bad_pose_is_refused(T, message):
    with pytest.raises(ValueError, match=message):
        kinelab.Robot("puma560").ik(T)


def test_a_bad_dh_array_is_refused():
    with pytest.raises(ValueError, match=r"shape \(n, 4\)"):
        kinelab.Robot.from_dh([[0.5, 0, 0]])
    with pytest.raises(ValueError, match="convention sideways is not one of: standard, modified"):
        kinelab.Robot.from_dh([[0.5, 0, 0, 0]], convention="sideways")
    with pytest.raises(ValueError, match="prismatic: give its limits"):
        kinelab.Robot.from_dh([[0.5, 0, 0, 0]], joint_types=["prismatic"])
    with pytest.raises(ValueError, match="joint_types\\[0\\]: spherical is not one of"):
        kinelab.Robot.from_dh([[0.5, 0, 0, 0]], joint_types=["spherical"])
    with pytest.raises(ValueError, match="lower"):
        kinelab.Robot.from_dh([[0.5, 0, 0, 0]], limits=[[1.0, -1.0]])
    with pytest.raises(ValueError):
        kinelab.Robot.from_dh([[math.nan, 0, 0, 0]])
