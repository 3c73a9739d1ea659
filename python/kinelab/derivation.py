"""A robot's derivation (``Robot.derive()``): the same one ``kinelab derive --what all`` writes.

Every part is there as the expression strings Kinelab writes for SymPy (``strings``), as LaTeX
(``latex``, one display per step, which Jupyter shows), and as text (``text``). Where SymPy can be
imported, ``T``, ``frames``, ``jacobian`` and ``determinant`` are SymPy matrices and expressions in
the joint variables (and the parameters kept as symbols); without it they are the strings.
"""

import json


def _sympy():
    try:
        import sympy
    except ImportError:
        return None
    return sympy


class Derivation:
    """The tool pose, each joint's A_i and T_0^i, the geometric Jacobian with its determinant, the
    analytical Jacobians and the closed-form IK, multiplied out in the joint variables."""

    def __init__(self, robot_name, parts):
        self.robot_name = robot_name
        self.strings = json.loads(parts["json"])
        self.text = parts["text"]
        self.steps = [{"title": title, "latex": latex, "note": note} for title, latex, note in parts["steps"]]
        self.latex = "\n\n".join(step["latex"] for step in self.steps)
        self._sympy = sympy = _sympy()
        self.sympy_available = sympy is not None
        names = self.strings["variables"] + list(self.strings["parameters"])
        self.symbols = {name: sympy.Symbol(name, real=True) for name in names} if sympy else {}
        self.variables = [self.symbols.get(name, name) for name in self.strings["variables"]]
        self.parameters = dict(self.strings["parameters"])
        self.T = self._matrix(self.strings["T"])
        self.frames = [{"A": self._matrix(f["A"]), "T": self._matrix(f["T"])} for f in self.strings.get("frames", [])]
        self.jacobian = self._matrix(self.strings["jacobian"]) if "jacobian" in self.strings else None
        determinant = self.strings.get("determinant") or {}
        self.determinant = self._expression(determinant["value"]) if determinant.get("value") else None
        self.singular = determinant.get("singular", "")
        self.ik = self.strings.get("ik")

    def _expression(self, text):
        return self._sympy.sympify(text, locals=self.symbols) if self._sympy else text

    def _matrix(self, rows):
        if not self._sympy:
            return [list(row) for row in rows]
        return self._sympy.Matrix([[self._expression(entry) for entry in row] for row in rows])

    def _repr_latex_(self):
        return "\n".join("$$" + step["latex"] + "$$" for step in self.steps)

    def __repr__(self):
        return self.text
