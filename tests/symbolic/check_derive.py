#!/usr/bin/env python3
"""`kinelab derive` against independent references, for every preset and the three test URDFs:

- truth: its JSON's T, jacobian and analytical Jacobians, read by SymPy's sympify, equal
  `kinelab fk` and `kinelab jacobian` (themselves checked against Orocos KDL) at random
  configurations to 1e-12 (relative to the largest entry);
- form: each preset's pose, parsed as written (parse_expr, evaluate=False), has no more count_ops
  than SymPy's trigsimp of the same product (tests/symbolic/reference/, see sympy_reference.py);
- names: the text's pose, its repeated sums named, is the JSON's once they are substituted;
- IK: each branch's closed-form formulas give one of `kinelab ik`'s solutions (SCARA-shaped arms);
- LaTeX: every fragment of --format latex typesets in KaTeX (Debian's katex, through node).

Usage: check_derive.py KINELAB DATA_DIR [NODE]   (without NODE the LaTeX check is not run)
"""
import json
import math
import os
import random
import subprocess
import sys
import tempfile

import sympy
from sympy.parsing.sympy_parser import parse_expr

HERE = os.path.dirname(os.path.abspath(__file__))
PRESETS = ["seed-scara", "planar-2r", "puma560", "stanford", "panda"]
URDFS = ["ur5-like.urdf", "panda.urdf", "seed-scara.urdf"]


def run(kinelab, *args):
    done = subprocess.run([kinelab, *args], capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"kinelab {' '.join(args)} failed ({done.returncode}): {done.stderr}")
    return done.stdout


def matrix(rows):
    return sympy.Matrix([[sympy.sympify(entry) for entry in row] for row in rows])


def largest_difference(a, b):
    return max(abs(float(x) - float(y)) for row_a, row_b in zip(a, b) for x, y in zip(row_a, row_b))


def check_truth(kinelab, label, derived, rng, robot=None):
    robot = robot or label
    variables = [sympy.Symbol(name) for name in derived["variables"]]
    pose = sympy.lambdify(variables, matrix(derived["T"]).tolist(), "math")
    jacobian = sympy.lambdify(variables, matrix(derived["jacobian"]).tolist(), "math")
    analytical = {}  # ZYZ and RPY: functions of q and the three angles
    for key, rows in derived.get("analytical", {}).items():
        if key in ("zyz", "rpy") and rows is not None:
            angles = [sympy.Symbol(a) for a in derived["analytical"]["angles"][key]]
            analytical[key] = (sympy.lambdify(variables + angles, matrix(rows).tolist(), "math"),
                               derived["analytical"]["angles"][key])
    for _ in range(4):
        q = [rng.uniform(-1.0, 1.0) for _ in variables]
        words = [repr(v) for v in q]
        fk = json.loads(run(kinelab, "fk", robot, *words, "--json"))
        J = json.loads(run(kinelab, "jacobian", robot, *words, "--json"))
        # 1e-12: the same sums of products, evaluated in another order
        checks = [("T", pose(*q), fk["pose"]), ("jacobian", jacobian(*q), J["J_base"])]
        for key, (function, names) in analytical.items():
            if J["analytical"][key]["defined"]:
                checks.append((key, function(*q, *[fk[key][name] for name in names]), J["analytical"][key]["J"]))
        for name, value, expected in checks:
            difference = largest_difference(value, expected)
            if difference > 1e-12 * (1 + max(abs(float(x)) for row in expected for x in row)):
                sys.exit(f"{label}: derived {name} differs from kinelab's numbers by {difference} at q = {q}")


def wrapped_difference(a, b):
    d = (a - b) % (2 * math.pi)
    return min(d, 2 * math.pi - d)


def check_ik(kinelab, robot, derived, rng):
    """Each branch's formulas, at a target the arm reaches, give one of `kinelab ik`'s solutions."""
    if derived.get("ik") is None:
        return
    targets = [sympy.Symbol(t) for t in derived["ik_targets"]]
    branches = [(b["branch"], sympy.lambdify(targets, [sympy.sympify(q) for q in b["q"]], "math")) for b in derived["ik"]]
    for _ in range(4):  # a SCARA-shaped arm: R R P R
        # within the seed SCARA's limits, so that kinelab ik solves it (the other elbow listed too)
        q = [rng.uniform(-1, 1), rng.choice([-1.4, 0.7]) * rng.uniform(0.3, 1), rng.uniform(0.3, 0.9), rng.uniform(-1, 1)]
        position = json.loads(run(kinelab, "fk", robot, *map(repr, q), "--json"))["position"]
        phi = rng.uniform(-3, 3)
        solved = json.loads(run(kinelab, "ik", robot, *map(repr, position + [phi]), "--json"))
        for name, formula in branches:
            value = formula(*position, phi)
            if not any(all(wrapped_difference(a, b) < 1e-9 for a, b in zip(value, s["q"])) for s in solved["solutions"]):
                sys.exit(f"{robot}: the formulas' {name} gives {value}, which kinelab ik does not list: {solved['solutions']}")


def check_named_sums(kinelab, robot, derived, rng):
    """The text's pose, its repeated sums named u1, u2, ... where it is too wide to align, is the
    JSON's pose once the names are substituted."""
    lines = run(kinelab, "derive", robot).splitlines()
    start = lines.index("T (tool pose) =") + 1
    entries, definitions = {}, {}
    for line in lines[start:]:
        if line.startswith("  (") and ") " in line:
            position, expression = line.strip().split(" ", 1)
            entries[tuple(int(k) - 1 for k in position.strip("()").split(","))] = expression
        elif line.startswith("  where "):
            name, expression = line[len("  where "):].split(" = ", 1)
            definitions[sympy.Symbol(name)] = sympy.sympify(expression)
        else:
            break
    if not definitions:
        return
    variables = [sympy.Symbol(name) for name in derived["variables"]]
    for (r, c), expression in entries.items():
        value = sympy.sympify(expression)
        while value.free_symbols & set(definitions):
            value = value.subs(definitions)
        expected = sympy.sympify(derived["T"][r][c])
        q = {v: rng.uniform(-2, 2) for v in variables}
        if abs(float(value.subs(q)) - float(expected.subs(q))) > 1e-12:
            sys.exit(f"{robot}: T({r + 1},{c + 1}) with its named sums is not the JSON's entry")


def check_form(robot, derived):
    with open(os.path.join(HERE, "reference", robot + ".json")) as f:
        reference = json.load(f)
    ours = sum(int(sympy.count_ops(parse_expr(entry, evaluate=False))) for row in derived["T"][:3] for entry in row)
    print(f"{robot}: pose count_ops {ours}, SymPy trigsimp {reference['total_count_ops']} "
          f"(its product and trigsimp took {reference['product_s'] + reference['trigsimp_s']:.2f} s)")
    if ours > reference["total_count_ops"]:
        sys.exit(f"{robot}: the derived pose ({ours} count_ops) is larger than SymPy's trigsimp ({reference['total_count_ops']})")


def check_latex(kinelab, node, robot):
    text = run(kinelab, "derive", robot, "--what", "all", "--format", "latex")
    with tempfile.NamedTemporaryFile("w", suffix=".tex", delete=False) as f:
        f.write(text)
    try:
        done = subprocess.run([node, os.path.join(HERE, "check_latex.js"), f.name], capture_output=True, text=True)
    finally:
        os.unlink(f.name)
    if done.returncode != 0:
        sys.exit(f"{robot}: KaTeX refused kinelab's LaTeX: {done.stdout}{done.stderr}")


def main():
    kinelab, data = sys.argv[1], sys.argv[2]
    node = sys.argv[3] if len(sys.argv) > 3 else None
    rng = random.Random(15)
    for robot in PRESETS + [os.path.join(data, urdf) for urdf in URDFS]:
        derived = json.loads(run(kinelab, "derive", robot, "--what", "all", "--format", "json"))
        check_truth(kinelab, robot, derived, rng)
        check_ik(kinelab, robot, derived, rng)
        check_named_sums(kinelab, robot, derived, rng)
        for description in ("dh", "ets", "screws"):  # the same robot in each description
            other = json.loads(run(kinelab, "derive", robot, "--what", "jacobian", "--as", description, "--format", "json"))
            check_truth(kinelab, f"{robot} --as {description}", other, rng, robot)
        if robot in PRESETS:
            check_form(robot, derived)
        if node:
            check_latex(kinelab, node, robot)
    print("kinelab derive agrees with SymPy, kinelab fk/jacobian" + (" and KaTeX" if node else ""))


if __name__ == "__main__":
    main()
