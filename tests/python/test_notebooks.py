"""The notebooks in examples/ executed as a reader would run them (nbclient, Debian's python3
kernel), and their outputs checked: the pictures are there and the numbers are right."""

import base64
import os
import re
import struct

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


def images_of(outputs, kind):
    return [o.data[kind] for o in outputs if kind in o.get("data", {})]


def test_the_sympy_notebook_multiplies_out_the_report_pose():
    outputs = run("sympy_forward_kinematics.ipynb")
    latex = images_of(outputs, "text/latex")
    assert any(text.startswith("$\\displaystyle") and "a_{1}" in text for text in latex), "T as SymPy's LaTeX, a1 kept"
    assert any(text.startswith("$$A_{1} = \\begin{bmatrix}") for text in latex), "the derivation's steps"
    text = text_of(outputs)
    assert "x = a1*cos(q1) + a2*cos(q1 + q2)" in text and "y = a1*sin(q1) + a2*sin(q1 + q2)" in text
    found = re.search(r"largest difference from Robot.fk: ([0-9.e+-]+)", text)
    assert found and float(found.group(1)) < 1e-12, text


def test_the_clik_notebook_plots_the_inverse_against_the_transpose():
    outputs = run("clik_inverse_vs_transpose.ipynb")
    assert images_of(outputs, "image/png"), "matplotlib's figure"
    assert any("err_norm" in svg for svg in images_of(outputs, "image/svg+xml")), "the app's plot as SVG"
    text = text_of(outputs)
    # The seed path with K = 500/s: the pseudo-inverse tracks to ~1e-8 m (1e-5 mm); the transpose's error is
    # what `kinelab clik seed-inverse-ik-start --method transpose --gain 500` prints.
    inverse = re.search(r"pseudo-inverse CLIK .*: max error ([0-9.e+-]+) mm", text)
    transpose = re.search(r"transpose CLIK .*: max error ([0-9.e+-]+) mm, RMS ([0-9.e+-]+) mm", text)
    assert inverse and transpose, text
    assert float(inverse.group(1)) < 1e-4 and float(transpose.group(1)) == 2.77 and float(transpose.group(2)) == 1.11
    assert "t, q1, q2, d3, q4, q1_dot" in text and "err_norm" in text


def test_the_rendered_frame_notebook_shows_the_arm():
    outputs = run("rendered_frame.ipynb")
    pictures = images_of(outputs, "image/png")
    assert len(pictures) == 2, "the frame and the view from above"
    png = base64.b64decode(pictures[0])
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and struct.unpack(">II", png[16:24]) == (960, 540)
    text = text_of(outputs)
    found = re.search(r"960x540 px, uint8; ([0-9]+)% of the pixels differ from the background", text)
    assert found and 5 <= int(found.group(1)) <= 80, text
