"""kinelab.Scene against the command line on the same code path: the run's numbers, its CSV
columns, the SVG plot and the rendered picture are the ones `kinelab clik`, `kinelab plot` and
`kinelab render` write; overrides are the scene file's own keys, checked as the file's are."""

import json
import os
import subprocess

import numpy as np
import pytest

import kinelab

SCENE = "seed-inverse-ik-start"


@pytest.fixture(scope="module")
def command(tmp_path_factory):
    """command(*arguments) -> stdout of the kinelab executable."""

    def run(*arguments):
        out = subprocess.run([os.environ["KINELAB_EXE"], *arguments], check=True, capture_output=True, text=True)
        return out.stdout

    return run


@pytest.fixture(scope="module")
def transpose():
    return kinelab.Scene(SCENE).clik(method="transpose", gain=50)


def test_a_scene_says_what_it_is():
    scene = kinelab.Scene(SCENE)
    assert scene.name == SCENE and scene.has_run and scene.duration == 40.0
    assert scene.robot.name == "seed-scara" and scene.robot.n == 4
    assert "pseudo-inverse" in scene.description and SCENE in repr(scene)
    assert SCENE in kinelab.scenes()


def test_a_run_is_the_command_lines_bit_for_bit(command, transpose):
    expected = json.loads(command("clik", SCENE, "--method", "transpose", "--gain", "50", "--json"))
    assert np.array_equal(transpose.q[-1], np.array(expected["final_q"]))
    assert transpose.max_error == expected["max_error"] and transpose.rms_error == expected["rms_error"]
    assert len(transpose) == expected["rows"] and transpose.method == "transpose"
    assert "transpose CLIK with K = 50/s" in transpose.description and not transpose.diverged


def test_the_columns_are_the_csv_logs(command, transpose, tmp_path):
    log = tmp_path / "log.csv"
    command("clik", SCENE, "--method", "transpose", "--gain", "50", "-o", str(log))
    header = log.read_text().splitlines()[0].split(",")
    assert transpose.columns == header
    written = tmp_path / "again.csv"
    transpose.save_csv(str(written))
    assert written.read_text() == log.read_text()
    numbers = np.loadtxt(log, delimiter=",", skiprows=1)
    for k, name in enumerate(header):  # the CSV has 10 significant digits
        assert np.allclose(transpose[name], numbers[:, k], rtol=1e-9, atol=1e-12), name


def test_columns_are_read_only_views_that_outlive_the_run(transpose):
    t = kinelab.Scene(SCENE).clik()["t"]
    err = kinelab.Scene(SCENE).clik().err_norm
    assert t.shape == err.shape == (40001,) and t.dtype == np.float64
    assert not t.flags.owndata and not t.flags.writeable
    assert t[0] == 0.0 and t[-1] == pytest.approx(40.0) and np.all(np.isfinite(err))
    assert transpose.log.shape == (len(transpose), len(transpose.columns))
    assert np.array_equal(transpose.log[:, transpose.columns.index("err_norm")], transpose["err_norm"])
    assert np.array_equal(transpose.q[:, 2], transpose["d3"])


def test_an_unknown_column_names_the_columns(transpose):
    with pytest.raises(KeyError, match="err_norm"):
        transpose["nothing"]
    with pytest.raises(AttributeError, match="nothing"):
        transpose.nothing
    assert "err_norm" in transpose and "nothing" not in transpose


def test_the_inverse_tracks_closer_than_the_transpose(transpose):
    inverse = kinelab.Scene(SCENE).clik()
    assert inverse.max_error < 1e-6 < transpose.max_error  # the seed path's figures: ~1e-8 m against 25 mm


@pytest.mark.parametrize(
    "overrides, message",
    [
        ({"method": "newton"}, r"^Scene\.clik: clik\.method: 'newton' is not one of"),
        ({"gain": -5}, r"clik\.gain"),
        ({"dt": 0.01, "gain": 500}, "K dt"),
        ({"speed": 2}, r"clik\.speed: unknown key \(allowed here: method, dt, gain"),
        ({"relax": ["rz"]}, r"clik\.relax\[0\]: 'rz' is not in the task, so it cannot be relaxed"),
    ],
)
def test_a_bad_override_is_named_as_a_scene_files_key(overrides, message):
    with pytest.raises(ValueError, match=message):
        kinelab.Scene(SCENE).clik(**overrides)


def test_changes_are_the_scene_files_keys():
    scene = kinelab.Scene(SCENE)
    slow = scene.with_changes(clik={"method": "transpose", "gain": np.float64(50)})
    assert "edited: transpose CLIK with K = 50/s" in slow.description
    assert scene.description.startswith("Seed path")  # the original is unchanged
    short = scene.with_changes(path={"waypoints": [[0.6, 0.5, 0.5], [0.7, 0.5, 0.6]],
                                     "segments": [{"type": "line", "duration": 2}]})
    assert short.duration == 2.0 and len(short.clik()) == 2001
    assert scene.display_time == 20.0 and short.display_time == 2.0  # a new path is shown at its end
    assert short.render(size=(64, 48)).width == 64
    with pytest.raises(ValueError, match="^Scene.with_changes: speed: unknown key"):
        scene.with_changes(speed=2)
    with pytest.raises(TypeError, match="object"):
        scene.with_changes(clik={"gain": object()})


def test_a_bare_robot_has_no_run_to_plot_or_time_to_show():
    bare = kinelab.Scene("seed-scara")
    assert not bare.has_run and bare.duration == 0.0
    with pytest.raises(ValueError, match="bare robot: it has no run"):
        bare.clik()
    with pytest.raises(ValueError, match="bare robot: it has no run to plot"):
        bare.plot()
    with pytest.raises(ValueError, match="bare robot: it has no run to show at a time t"):
        bare.render(t=1.0)
    with pytest.raises(ValueError, match="bare robot: it has no run to run"):
        bare.clik(method="transpose")
    assert bare.render(size=(64, 48), q=[0.1, -0.2, 0.3, 0.0]).width == 64


def test_a_missing_scene_file_is_file_not_found():
    with pytest.raises(FileNotFoundError, match="nowhere/scene.yaml"):
        kinelab.Scene("nowhere/scene.yaml")


def test_the_plot_is_the_commands_svg(command, tmp_path):
    svg = tmp_path / "plot.svg"
    command("plot", SCENE, "--series", "err_norm,q1", "--size", "900x300", "-o", str(svg))
    plot = kinelab.Scene(SCENE).plot(series=["err_norm", "q1"], size=(900, 300))
    assert plot.text == svg.read_text() and plot._repr_svg_() == plot.text
    assert "err_norm" in plot.text and "</svg>" in plot.text
    with pytest.raises(ValueError, match="series: .*nothing"):
        kinelab.Scene(SCENE).plot(series=["nothing"])
    with pytest.raises(ValueError, match="size width: must be from 16"):
        kinelab.Scene(SCENE).plot(size=(5, 300))
    with pytest.raises(ValueError, match="fit_from: "):
        kinelab.Scene(SCENE).plot(fit_from=float("inf"))


def test_the_picture_is_the_commands_png(command, tmp_path):
    png = tmp_path / "frame.png"
    command("render", SCENE, "--size", "320x240", "--time", "12", "-o", str(png))
    frame = kinelab.Scene(SCENE).render(t=12, size=(320, 240))
    assert frame._repr_png_() == png.read_bytes()
    assert frame.rgba.shape == (240, 320, 4) and frame.rgba.dtype == np.uint8 and not frame.rgba.flags.writeable
    assert np.any(frame.rgba != frame.rgba[0, 0]), "something is drawn"
    saved = tmp_path / "saved.png"
    frame.save(str(saved))
    assert saved.read_bytes() == png.read_bytes()


def test_render_refuses_what_it_cannot_show():
    scene = kinelab.Scene(SCENE)
    with pytest.raises(ValueError, match=r"t = 50 s is outside the run \[0, 40\] s"):
        scene.render(t=50)
    with pytest.raises(ValueError, match="view: 'upside' is not one of"):
        scene.render(view="upside")
    with pytest.raises(ValueError, match="show: 'clouds' is not one of"):
        scene.render(show=["clouds"])
    with pytest.raises(ValueError, match=r"q has shape \(2,\)"):
        scene.render(q=[0.1, 0.2])
    with pytest.raises(ValueError, match=r"size 3840x3840 is 14,745,600 pixels; at most 8,294,400"):
        scene.render(size=(3840, 3840))
    with pytest.raises(ValueError, match="t = nan s is outside the run"):
        scene.render(t=float("nan"))
    with pytest.raises(ValueError, match="msaa: 1, 2 or 4 samples per pixel, not 3"):
        scene.render(msaa=3)
    with pytest.raises(ValueError, match=r"q: joint d3: must lie in \[-1000, 1000\] m, got 1e\+09 m"):
        scene.render(q=[0.1, 0.2, 1e9, 0.0])
    with pytest.raises(ValueError, match="tip= picks a URDF's chain"):
        kinelab.Scene(SCENE, tip="tool")
    with pytest.raises(FileNotFoundError, match="no folder"):
        scene.render(size=(64, 64)).save("/nowhere/frame.png")
