"""Robot.derive(): the derivation `kinelab derive --what all` writes, as SymPy matrices, strings,
LaTeX and text; checked against the command line and against the robot's own numbers."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest
import sympy

import kinelab


def derive_command(*arguments):
    out = subprocess.run([os.environ["KINELAB_EXE"], "derive", *arguments], check=True, capture_output=True, text=True)
    return out.stdout


def test_the_strings_and_text_are_the_commands():
    derivation = kinelab.Robot("seed-scara").derive(keep=["a1", "a2"])
    assert derivation.strings == json.loads(derive_command("seed-scara", "--what", "all", "--keep", "a1,a2",
                                                           "--format", "json"))
    assert derivation.text == derive_command("seed-scara", "--what", "all", "--keep", "a1,a2")


def test_the_pose_is_a_sympy_matrix_equal_to_fk():
    robot = kinelab.Robot("stanford")
    derivation = robot.derive()
    assert isinstance(derivation.T, sympy.Matrix) and derivation.T.shape == (4, 4)
    q = np.array([0.3, -0.4, 0.5, 0.7, -0.2, 1.1])
    values = dict(zip(derivation.variables, q))
    T = np.array(derivation.T.subs(values).evalf(), dtype=float)
    assert np.allclose(T, robot.fk(q), atol=1e-12)
    J = np.array(derivation.jacobian.subs(values).evalf(), dtype=float)
    assert np.allclose(J, robot.jacobian(q), atol=1e-12)
    assert len(derivation.frames) == 6 and derivation.frames[0]["A"].shape == (4, 4)


def test_kept_parameters_are_symbols_with_their_values():
    derivation = kinelab.Robot("seed-scara").derive(keep=["a1", "a2"])
    a1, a2 = derivation.symbols["a1"], derivation.symbols["a2"]
    q1, q2 = derivation.variables[:2]
    x = sympy.simplify(derivation.T[0, 3])
    assert sympy.simplify(x - (a1 * sympy.cos(q1) + a2 * sympy.cos(q1 + q2))) == 0
    assert derivation.parameters == {"a1": 0.5, "a2": 0.5}
    # The square task block (x, y, z) of the seed SCARA: det = -a1 a2 sin q2 (z is d3's alone).
    assert sympy.simplify(derivation.determinant**2 - (a1 * a2 * sympy.sin(q2))**2) == 0, derivation.determinant
    assert "q2" in derivation.singular


def test_the_latex_is_the_steps_for_jupyter():
    derivation = kinelab.Robot("seed-scara").derive(abbreviate=True)
    assert derivation.steps and all(step["latex"] for step in derivation.steps)
    latex = derivation._repr_latex_()
    assert latex.startswith("$$") and "\\begin{bmatrix}" in latex and "c_{12}" in latex
    assert derivation.latex.count("\n\n") == len(derivation.steps) - 1


@pytest.mark.parametrize(
    "arguments, message",
    [
        ({"keep": ["a9"]}, "keep: .*a9"),
        ({"keep": "a9"}, "keep: .*a9"),
        ({"description": "quaternions"}, "description: 'quaternions' is not one of"),
        ({"description": "screws", "convention": "modified"}, "convention chooses a D-H table"),
    ],
)
def test_bad_choices_are_value_errors(arguments, message):
    with pytest.raises(ValueError, match=message):
        kinelab.Robot("seed-scara").derive(**arguments)


def test_without_sympy_the_parts_are_the_strings():
    script = (
        "import sys; sys.modules['sympy'] = None\n"  # import sympy then fails, as where it is not installed
        "import kinelab\n"
        "d = kinelab.Robot('seed-scara').derive()\n"
        "assert not d.sympy_available and d.T == d.strings['T'] and isinstance(d.T[0][3], str), d.T\n"
        "assert d.variables == ['q1', 'q2', 'd3', 'q4'] and d._repr_latex_().startswith('$$')\n"
        "print(d.T[0][3])\n")
    out = subprocess.run([sys.executable, "-c", script], check=True, capture_output=True, text=True)
    assert "cos(q1)" in out.stdout


def test_keep_takes_one_name_or_names_or_all():
    assert kinelab.Robot("seed-scara").derive(keep="a1").parameters == {"a1": 0.5}
    every = kinelab.Robot("seed-scara").derive(keep="all").parameters
    assert {"a1", "a2"} <= set(every) and every["a1"] == 0.5 and all(name not in every for name in ("q1", "d3"))
    with pytest.raises(TypeError, match=r"keep: parameter names \(\['a1', 'alpha2'\]\) or 'all'"):
        kinelab.Robot("seed-scara").derive(keep=["a1", 2])
