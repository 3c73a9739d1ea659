#!/usr/bin/env python3
"""SymPy's simplest form of each preset's tool pose: the reference that Kinelab's derived pose must
not be larger than (tests/symbolic/check_derive.py compares them with count_ops).

The product is built here from the preset's own robot file, independently of Kinelab: the D-H rows
in their convention, the tool's translation and roll-pitch-yaw, constant angles within 1e-9 rad of
a multiple of 90 deg taken exactly (so the Panda's 1.570796326794897 is pi/2), then trigsimp.
SymPy takes minutes on the Puma and the Panda, so its results are committed; regenerate them with

    /usr/bin/python3 tests/symbolic/sympy_reference.py [PRESET ...]

(every preset when none is named), which rewrites tests/symbolic/reference/PRESET.json.
"""
import json
import math
import os
import sys
import tempfile
import time

import sympy
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROBOTS = os.path.join(HERE, "..", "..", "assets", "robots")
REFERENCE = os.path.join(HERE, "reference")


def exact_angle(value):
    """An angle in rad as SymPy takes it: k*pi/2 when within 1e-9 of it, else the float."""
    quarter = round(value / (math.pi / 2))
    if abs(value - quarter * math.pi / 2) <= 1e-9:
        return sympy.Rational(quarter, 2) * sympy.pi
    return sympy.Float(repr(value))


def number(value):
    return sympy.Integer(int(value)) if float(value).is_integer() else sympy.Float(repr(float(value)))


def rot(axis, angle):
    c, s = sympy.cos(angle), sympy.sin(angle)
    u, v = (axis + 1) % 3, (axis + 2) % 3
    m = sympy.eye(4)
    m[u, u], m[u, v], m[v, u], m[v, v] = c, -s, s, c
    return m


def trans(axis, length):
    m = sympy.eye(4)
    m[axis, 3] = length
    return m


def tool_transform(tool, to_rad):
    m = sympy.eye(4)
    if tool is None:
        return m
    roll, pitch, yaw = (exact_angle(to_rad(v)) for v in tool.get("rpy", [0, 0, 0]))
    m = rot(2, yaw) * rot(1, pitch) * rot(0, roll)
    for i, t in enumerate(tool.get("translation", [0, 0, 0])):
        m[i, 3] = number(t)
    return m


def pose(robot):
    to_rad = (lambda v: math.radians(v)) if robot["units"]["angle"] == "deg" else (lambda v: float(v))
    standard = robot["dh"]["convention"] == "standard"
    T = sympy.eye(4)
    for j, (joint, row) in enumerate(zip(robot["joints"], robot["dh"]["rows"])):
        variable = sympy.Symbol(joint["name"])
        theta = exact_angle(to_rad(row.get("theta", 0)))
        d = number(row.get("d", 0))
        if joint["type"] == "revolute":
            theta = variable + theta
        else:
            d = variable + d
        z = rot(2, theta) * trans(2, d)
        x = rot(0, exact_angle(to_rad(row.get("alpha", 0)))) * trans(0, number(row.get("a", 0)))
        T = T * (z * x if standard else x * z)
    return T * tool_transform(robot.get("tool"), to_rad)


def reference(name):
    with open(os.path.join(ROBOTS, name + ".yaml")) as f:
        robot = yaml.safe_load(f)
    start = time.perf_counter()
    product = pose(robot)
    multiplied = time.perf_counter() - start
    simplified = product.applyfunc(sympy.trigsimp)
    simplify_s = time.perf_counter() - start - multiplied
    rows = [[simplified[i, j] for j in range(4)] for i in range(3)]
    counts = [[int(sympy.count_ops(e)) for e in row] for row in rows]
    return {
        "robot": name,
        "sympy": sympy.__version__,
        "command": "/usr/bin/python3 tests/symbolic/sympy_reference.py " + name,
        "product_s": round(multiplied, 3),
        "trigsimp_s": round(simplify_s, 3),
        "count_ops": counts,
        "total_count_ops": sum(map(sum, counts)),
        "pose": [[str(e) for e in row] for row in rows],
    }


def write_atomically(path, text):
    fd, temporary = tempfile.mkstemp(dir=os.path.dirname(path), suffix=".tmp")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(temporary, path)


def main(names):
    os.makedirs(REFERENCE, exist_ok=True)
    names = names or sorted(f[:-5] for f in os.listdir(ROBOTS) if f.endswith(".yaml"))
    for name in names:
        result = reference(name)
        write_atomically(os.path.join(REFERENCE, name + ".json"), json.dumps(result, indent=1) + "\n")
        print(f"{name}: count_ops {result['total_count_ops']}, product {result['product_s']} s, "
              f"trigsimp {result['trigsimp_s']} s")


if __name__ == "__main__":
    main(sys.argv[1:])
