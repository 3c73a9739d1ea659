"""kinelab.Robot: numbers bit for bit equal to the C++ library's, shapes and dtypes, known values,
Jacobians against finite differences, IK with every branch, robots from a D-H array."""

import math

import numpy as np
import pytest

import kinelab

ROBOTS = ["seed-scara", "puma560", "panda", "stanford"]


def configurations(robot, count, seed):
    """Seeded configurations within the joint limits."""
    rng = np.random.default_rng(seed)
    lower, upper = robot.limits[:, 0], robot.limits[:, 1]
    return lower + (upper - lower) * rng.random((count, robot.n))


@pytest.mark.parametrize("name", ROBOTS)
def test_fk_and_jacobian_are_the_libraries_to_the_bit(name, reference):
    robot = kinelab.Robot(name)
    for q in configurations(robot, 5, seed=7):
        T, J = reference(name, q)
        assert np.array_equal(robot.fk(q), T), "the same code path gives the same bits"
        assert np.array_equal(robot.jacobian(q), J)


@pytest.mark.parametrize("name", ROBOTS)
def test_a_batch_is_each_configuration_alone(name):
    robot = kinelab.Robot(name)
    Q = configurations(robot, 257, seed=3)
    poses, jacobians = robot.fk(Q), robot.jacobian(Q, threads=3)
    assert poses.shape == (257, 4, 4) and jacobians.shape == (257, 6, robot.n)
    for k in (0, 1, 128, 256):
        assert np.array_equal(poses[k], robot.fk(Q[k]))
        assert np.array_equal(jacobians[k], robot.jacobian(Q[k]))
    assert np.array_equal(robot.fk(Q, threads=1), poses), "the same for any thread count"


def test_shapes_and_dtypes():
    robot = kinelab.Robot("seed-scara")
    q = [0.1, -0.2, 0.5, 0.3]
    for array, shape, dtype in [
        (robot.fk(q), (4, 4), np.float64),
        (robot.jacobian(q), (6, 4), np.float64),
        (robot.limits, (4, 2), np.float64),
        (robot.workspace(n=1000), (1000, 3), np.float32),
        (robot.fk(np.zeros((3, 4))), (3, 4, 4), np.float64),
        (robot.fk(np.zeros((0, 4))), (0, 4, 4), np.float64),
    ]:
        assert array.shape == shape and array.dtype == dtype
        assert array.flags["C_CONTIGUOUS"], "row-major"
    assert robot.n == 4 and robot.joint_names == ["q1", "q2", "d3", "q4"]
    assert robot.joint_types == ["revolute", "revolute", "prismatic", "revolute"]


def test_the_seed_scara_stretched_out():
    # The seed report's arm: a1 = a2 = 0.5 m, the tool down (ERRATA: d4 = 0).
    T = kinelab.Robot("seed-scara").fk([0.0, 0.0, 0.5, 0.0])
    assert np.allclose(T[:3, 3], [1.0, 0.0, 0.5], atol=1e-15)
    assert np.allclose(T[:3, 2], [0.0, 0.0, -1.0], atol=1e-15), "the tool's z axis points down"
    assert np.array_equal(T[3], [0.0, 0.0, 0.0, 1.0])


@pytest.mark.parametrize("name", ROBOTS)
def test_the_jacobian_is_the_derivative_of_fk(name):
    robot = kinelab.Robot(name)
    h = 1e-6
    for q in configurations(robot, 3, seed=11):
        J = robot.jacobian(q)
        for i in range(robot.n):
            step = np.zeros(robot.n)
            step[i] = h
            plus, minus = robot.fk(q + step), robot.fk(q - step)
            v = (plus[:3, 3] - minus[:3, 3]) / (2 * h)
            dR = (plus[:3, :3] - minus[:3, :3]) / (2 * h) @ robot.fk(q)[:3, :3].T
            w = np.array([dR[2, 1], dR[0, 2], dR[1, 0]])
            # Central differences are exact to O(h^2) ~ 1e-12, above rounding's 1e-10 / h.
            assert np.allclose(J[:3, i], v, atol=1e-8) and np.allclose(J[3:, i], w, atol=1e-8)


def test_ik_gives_every_branch_and_each_reaches_the_pose():
    robot = kinelab.Robot("puma560")
    q = np.array([0.3, 0.8, -0.4, 0.5, 0.7, -0.2])  # within the limits
    T = robot.fk(q)
    result = robot.ik(T)
    assert result.status == "solved" and result.reason == ""
    assert len(result) == 8, "a spherical wrist's eight branches"
    assert len({s.branch for s in result}) == 8
    for s in result:
        assert not s.numerical
        assert np.allclose(robot.fk(s.q), T, atol=1e-9)
    assert any(np.allclose(s.q, q, atol=1e-9) for s in result), "the configuration it came from is one"
    assert [s.within_limits for s in result] == sorted((s.within_limits for s in result), reverse=True)


def test_a_scara_has_two_elbows_and_cannot_tilt_its_tool():
    robot = kinelab.Robot("seed-scara")
    T = robot.fk([0.4, -0.9, 0.6, 0.2])
    result = robot.ik(T)
    assert sorted(s.branch for s in result)[0].startswith("q2")
    assert len(result) >= 2 and all(np.allclose(robot.fk(s.q), T, atol=1e-9) for s in result)
    tilted = T.copy()
    tilted[:3, :3] = T[:3, :3] @ np.array([[1, 0, 0], [0, math.cos(0.3), -math.sin(0.3)], [0, math.sin(0.3), math.cos(0.3)]])
    none = robot.ik(tilted)
    assert len(none) == 0 and not none
    assert "tilts the tool" in none.reason, none.reason


def test_an_arm_without_a_closed_form_gets_the_numerical_solution():
    robot = kinelab.Robot("panda")
    q = np.array([0.1, -0.3, 0.2, -1.8, 0.1, 1.6, 0.4])
    result = robot.ik(robot.fk(q))
    assert len(result) == 1 and result[0].numerical and result[0].branch == "numerical"
    assert np.allclose(robot.fk(result[0].q), robot.fk(q), atol=1e-8)


def test_an_unreachable_target_is_empty_with_its_reason():
    far = np.eye(4)
    far[:3, 3] = [5.0, 0.0, 0.5]
    far[:3, :3] = np.diag([1.0, -1.0, -1.0])
    for name in ("seed-scara", "puma560", "panda"):
        result = kinelab.Robot(name).ik(far)
        assert len(result) == 0 and result.reason, name
        assert result.status in ("out of reach", "not converged"), result.status


def test_a_robot_from_a_dh_array():
    # A planar 2R arm: x = l1 cos q1 + l2 cos(q1 + q2), y likewise with sines.
    robot = kinelab.Robot.from_dh([[0.7, 0, 0, 0], [0.4, 0, 0, 0]], name="planar")
    q1, q2 = 0.6, -1.1
    T = robot.fk([q1, q2])
    assert np.allclose(T[:2, 3], [0.7 * math.cos(q1) + 0.4 * math.cos(q1 + q2), 0.7 * math.sin(q1) + 0.4 * math.sin(q1 + q2)], atol=1e-15)
    text = repr(robot)
    assert "planar" in text and "standard D-H" in text and "0.7000" in text, text
    slider = kinelab.Robot.from_dh([[0, 0, 0, 0]], joint_types=["prismatic"], limits=[[0, 0.3]])
    assert np.allclose(slider.fk([0.2])[:3, 3], [0, 0, 0.2])
    modified = kinelab.Robot.from_dh([[0, 0, 0, 0], [0.5, math.pi / 2, 0, 0]], convention="modified")
    assert "modified D-H" in repr(modified)


def test_the_docstrings_say_the_units():
    assert "rad" in kinelab.Robot.fk.__doc__ and "(4, 4)" in kinelab.Robot.fk.__doc__
    assert "(6, n)" in kinelab.Robot.jacobian.__doc__
    assert "seed-scara" in kinelab.presets()


@pytest.mark.parametrize("name", ROBOTS)
def test_fk_agrees_with_numpy_from_the_dh_table(name):
    from numpy_fk import dh_fk

    robot = kinelab.Robot(name)
    Q = configurations(robot, 50, seed=5)
    # The library folds constant factors into one chain; the table's products round differently.
    assert np.allclose(robot.fk(Q), dh_fk(robot, Q), rtol=0, atol=1e-12)
    assert robot.dh.shape == (robot.n, 4) and robot.dh_convention in ("standard", "modified")
