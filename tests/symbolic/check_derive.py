#!/usr/bin/env python3
"""`kinelab derive` against independent references, for every preset, the three test URDFs and a
tilted Puma:

- truth: its JSON's T, jacobian and analytical Jacobians, read by SymPy's sympify, equal
  `kinelab fk` and `kinelab jacobian` (themselves checked against Orocos KDL) at random
  configurations to 1e-12 (relative to the largest entry);
- form: each preset's pose, parsed as written (parse_expr, evaluate=False), has no more count_ops
  than SymPy's trigsimp of the same product (tests/symbolic/reference/, see sympy_reference.py);
- names: the text's pose, its repeated sums named, is the JSON's once they are substituted;
- IK: each branch's closed-form formulas, evaluated step by step, give a different one of `kinelab ik`'s
  solutions, and every solution is a branch's (SCARA-shaped arms and spherical wrists);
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
FILES = ["tilted-puma.yaml"]  # no axis along a base axis: the general case of the IK formulas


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


def branch_function(branch):
    """The branch's steps, each sympified and compiled: a function of the targets giving every
    named value (the joints among them) and the branch's q."""
    steps = []
    for name, text in branch["steps"]:
        expression = sympy.sympify(text)
        symbols = sorted(expression.free_symbols, key=str)
        steps.append((name, [str(s) for s in symbols], sympy.lambdify(symbols, expression, "math")))
    q = []
    for text in branch["q"]:
        expression = sympy.sympify(text)
        symbols = sorted(expression.free_symbols, key=str)
        q.append(([str(s) for s in symbols], sympy.lambdify(symbols, expression, "math")))

    def evaluate(targets):
        values = dict(targets)
        for name, symbols, function in steps:
            values[name] = function(*[values[s] for s in symbols])
        return [function(*[values[s] for s in symbols]) for symbols, function in q], values
    return evaluate


def scara_target(kinelab, robot, rng):
    # within the seed SCARA's limits, so that kinelab ik solves it (the other elbow listed too)
    q = [rng.uniform(-1, 1), rng.choice([-1.4, 0.7]) * rng.uniform(0.3, 1), rng.uniform(0.3, 0.9), rng.uniform(-1, 1)]
    position = json.loads(run(kinelab, "fk", robot, *map(repr, q), "--json"))["position"]
    phi = rng.uniform(-3, 3)
    return dict(zip(["px", "py", "pz", "phi"], position + [phi])), position + [phi]


def wrist_target(kinelab, robot, joints, rng):
    # within the limits (so that kinelab ik lists its solutions) and away from the singularities
    # (q5 near 0, the elbow stretched), where branches coincide
    for _ in range(1000):
        q = [rng.uniform(-1.2, 1.2) for _ in joints]
        q[4] = rng.choice([-1, 1]) * rng.uniform(0.4, 1.2)
        fk = json.loads(run(kinelab, "fk", robot, *map(repr, q), "--json"))
        if not fk["outside_limits"]:
            break
    else:
        sys.exit(f"{robot}: no configuration within the limits in 1000 tries")
    targets = {"px": fk["position"][0], "py": fk["position"][1], "pz": fk["position"][2]}
    for i in range(3):
        for j in range(3):
            targets[f"r{i + 1}{j + 1}"] = fk["pose"][i][j]
    return targets, fk["position"] + [fk["rpy"][name] for name in ("roll", "pitch", "yaw")]


def check_ik(kinelab, robot, derived, rng):
    """Each branch's formulas, evaluated step by step at a target the arm reaches, give one of
    `kinelab ik`'s solutions, each branch a different one, and every solution is some branch's."""
    if derived.get("ik") is None:
        return
    branches = [(b["branch"], branch_function(b)) for b in derived["ik"]]
    joints = derived["variables"]
    for _ in range(4):
        if derived["ik_targets"][-1] == "phi":
            targets, words = scara_target(kinelab, robot, rng)
        else:
            targets, words = wrist_target(kinelab, robot, joints, rng)
        solved = json.loads(run(kinelab, "ik", robot, *map(repr, words), "--json"))["solutions"]
        matched = set()
        for name, evaluate in branches:
            value, values = evaluate(targets)
            if any(abs(v - values[joint]) > 1e-12 for v, joint in zip(value, joints)):
                sys.exit(f"{robot}: the {name} branch's q {value} is not its steps' joints")
            hits = [k for k, s in enumerate(solved) if all(wrapped_difference(a, b) < 1e-9 for a, b in zip(value, s["q"]))]
            if not hits:
                sys.exit(f"{robot}: the formulas' {name} gives {value}, which kinelab ik does not list: {solved}")
            matched.add(hits[0])
        if len(matched) != len(branches) or len(solved) != len(branches):
            sys.exit(f"{robot}: {len(branches)} branches matched {len(matched)} of kinelab ik's {len(solved)} solutions")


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
    for robot in PRESETS + [os.path.join(data, file) for file in URDFS + FILES]:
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
