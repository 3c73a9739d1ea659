"""What the tests share: the C++ library's own numbers (tests/python/reference_numbers.cpp) and the
test data folder, both named by ctest's environment."""

import os
import subprocess

import numpy as np
import pytest


@pytest.fixture(scope="session")
def reference():
    """reference(robot, q) -> (T (4, 4), J (6, n)) as the C++ library computes them, exactly."""
    program = os.environ["KINELAB_REFERENCE"]

    def numbers(robot, q):
        out = subprocess.run([program, robot] + [repr(float(v)) for v in q], check=True, capture_output=True, text=True)
        values = [float.fromhex(line) for line in out.stdout.split()]
        n = len(q)
        return np.array(values[:16]).reshape(4, 4), np.array(values[16:]).reshape(6, n)

    return numbers


@pytest.fixture(scope="session")
def data():
    """The path of a file in tests/data."""
    return lambda name: os.path.join(os.environ["KINELAB_TEST_DATA"], name)
