"""The notebooks in examples/ executed as a reader would run them (nbclient, Debian's python3
kernel), and their outputs checked: the pictures are there and the numbers are right."""

import os
import re

import nbformat
import pytest
from nbclient import NotebookClient

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples")


def run(name):
    notebook = nbformat.read(os.path.join(EXAMPLES, name), as_version=4)
    # The kernel inherits the environment: PYTHONPATH names the built module.
    NotebookClient(notebook, timeout=120, kernel_name="python3", resources={"metadata": {"path": EXAMPLES}}).execute()
    outputs = [o for cell in notebook.cells if cell.cell_type == "code" for o in cell.outputs]
    for o in outputs:
        assert o.output_type != "error", "".join(o.get("traceback", []))
    return outputs


def text_of(outputs):
    return "".join(o.get("text", "") for o in outputs if o.output_type == "stream") + "".join(
        o.data.get("text/plain", "") for o in outputs if o.output_type in ("execute_result", "display_data"))


def test_the_workspace_notebook_draws_the_annulus():
    outputs = run("workspace.ipynb")
    assert any("image/png" in o.get("data", {}) for o in outputs), "a scatter plot"
    text = text_of(outputs)
    found = re.search(r"200000 points; distance from joint 1's axis ([0-9.]+) to ([0-9.]+) m", text)
    assert found, text
    # a1 = a2 = 0.5 m and q2 in [-90, 45] deg: r = sqrt(0.5 + 0.5 cos q2) spans [sqrt(0.5), 1].
    assert abs(float(found.group(1)) - 0.5**0.5) < 0.005 and abs(float(found.group(2)) - 1.0) < 0.005
    assert "seed-scara" in text and "standard D-H" in text, "the robot's table, shown by repr"
