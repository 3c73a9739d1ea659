// kinelab.Scene: a built-in scene, a scene file, or a bare robot; its run changed with the scene
// file's own keys, run (CLIK), rendered headless through EGL and plotted as SVG.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <sstream>
#include <tuple>

#include "array_views.hpp"
#include "bindings.hpp"
#include "clik_figures.hpp"
#include "errors.hpp"
#include "plot_svg.hpp"
#include "py_robot.hpp"
#include "py_scene.hpp"
#include "render_options.hpp"
#include "render_request.hpp"
#include "scene_still.hpp"
#include "usage_error.hpp"

namespace py = pybind11;

namespace kinelab::python {
namespace {

PyScene load(const std::string& name_or_path, const std::optional<std::string>& tip) {
  requireFileIfPath(name_or_path, "scene or robot");
  return {std::make_shared<const SceneDocument>(loadDocument(name_or_path, urdfOptionsFor(name_or_path, tip)))};
}

/// The scene's run, or a ValueError saying that a bare robot has none.
const SceneMotion& runOf(const SceneDocument& document, const char* what) {
  if (!document.motion)
    throw py::value_error(document.name + " is a bare robot: it has no run " + what +
                          "; load a scene, or give it a path with with_changes(path=...)");
  return *document.motion;
}

/// `changes` (the scene file's run keys as Python values) as the YAML text the scene reader reads (JSON).
std::string changesText(const py::dict& changes) {
  const py::cpp_function plain([](const py::handle& value) -> py::object {
    if (py::hasattr(value, "tolist")) return value.attr("tolist")();  // NumPy scalars and arrays
    throw py::type_error("a change must be numbers, text, lists or dicts, not " +
                         std::string(py::str(py::type::handle_of(value).attr("__name__"))));
  });
  return py::module_::import("json").attr("dumps")(changes, py::arg("default") = plain).cast<std::string>();
}

PyScene withChanges(const PyScene& self, const py::dict& changes, const char* source) {
  const SceneDocument& original = *self.document;
  if (!original.motion && !changes.contains("path")) runOf(original, "to change");
  SceneDocument changed = original;
  changed.motion =
      changedMotion(changesText(changes), source, original.robot, original.motion ? &*original.motion : nullptr);
  if (changes.contains("path")) changed.display.time = changed.motion->path.duration();  // as a scene file's
  changed.stamps = freshStamps();
  changed.description = editedDescription(changed);
  return {std::make_shared<const SceneDocument>(std::move(changed))};
}

std::pair<int, int> pictureSize(const std::pair<int, int>& size) {
  checkImageSize(size.first, size.second, "size");
  return size;
}

std::vector<ViewItem> viewItems(const std::vector<std::string>& names, const char* what) {
  std::vector<ViewItem> items;
  for (const std::string& name : names) items.push_back(choiceOf(kViewItemNames, name, what));
  return items;
}

struct RenderArguments {
  std::optional<double> t;
  std::pair<int, int> size;
  std::optional<std::string> view;
  py::object q;
  std::vector<std::string> show, hide;
  bool dark = false;
  int msaa = 4;
};

PyImage render(const PyScene& self, const RenderArguments& a) {
  SceneDocument document = *self.document;
  RenderRequest request;
  std::tie(request.width, request.height) = pictureSize(a.size);
  if (a.msaa != 1 && a.msaa != 2 && a.msaa != 4)
    throw py::value_error("msaa: 1, 2 or 4 samples per pixel, not " + std::to_string(a.msaa));
  request.msaa = a.msaa;
  if (a.t) {
    runOf(document, "to show at a time t");
    if (const double duration = documentDuration(document); !(*a.t >= 0.0 && *a.t <= duration)) {
      std::ostringstream message;
      message << "t = " << *a.t << " s is outside the run [0, " << duration << "] s";
      throw py::value_error(message.str());
    }
  }
  request.time = a.t;
  if (!a.q.is_none()) {
    const Configurations c = configurations(a.q, document.robot.dof(), document.robot.name());
    if (c.batch) throw py::value_error("q: one configuration of shape (" + std::to_string(document.robot.dof()) + ",)");
    request.q = std::vector<double>(c.data, c.data + document.robot.dof());
    for (int i = 0; i < document.robot.dof(); ++i) {  // applyRequest's check would name the command's --q
      const Joint& joint = document.robot.joints()[i];
      requireInRange("q: joint " + joint.name, joint.isRevolute() ? ranges::kAngle : ranges::kLength, (*request.q)[i]);
    }
  }
  if (a.view) request.camera = choiceOf(kViewKindNames, *a.view, "view");
  request.show = viewItems(a.show, "show");
  request.hide = viewItems(a.hide, "hide");
  request.dark = a.dark;
  ViewState view = initialView(document);
  applyRequest(request, document, view);
  const auto shown = std::make_shared<const SceneDocument>(std::move(document));
  py::gil_scoped_release unlocked;
  return {std::make_shared<const Image>(sceneStill(shown, view, request.width, request.height, request.msaa))};
}

struct PlotArguments {
  std::vector<std::string> series;
  std::pair<int, int> size;
  bool log = false;
  std::optional<double> fit_from;
  float ui_scale = 1.0f;
  bool dark = false;
};

PySvg plotRun(const PyScene& self, const PlotArguments& a) {
  const SceneMotion& motion = runOf(*self.document, "to plot");
  if (a.series.empty()) throw py::value_error("series: name at least one log column, e.g. ['err_norm', 'q1']");
  PlotStillRequest still;
  std::tie(still.width, still.height) = pictureSize(a.size);
  requireInRange("ui_scale", ranges::kUiScale, a.ui_scale);
  still.ui_scale = a.ui_scale;
  still.light = !a.dark;
  if (a.fit_from) requireInRange("fit_from", ranges::kTime, *a.fit_from);  // before the run's work
  const PyClikRun run = runClikOf(self.document);
  plot::Figure figure;
  try {
    figure = markedRunFigure(*run.result, self.document->robot, motion.path, a.series, a.log);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("series: ") + e.what());
  }
  return {plotSvg(figure, a.fit_from ? plot::fitView(figure, *a.fit_from) : plot::fitView(figure), still)};
}

}  // namespace

void bindScene(py::module_& module) {
  py::class_<PyScene>(module, "Scene",
                      "A scene: a built-in scene's name (kinelab.scenes()), a scene file (YAML), or a bare robot (a\n"
                      "preset, robot file or URDF). Its run is CLIK along its path; SI units throughout.")
      .def(py::init(&load), py::arg("name_or_path"), py::arg("tip") = py::none(),
           "Raises FileNotFoundError for a file that is not there, ValueError for one that is wrong (file:line: key: "
           "why).")
      .def_property_readonly("name", [](const PyScene& s) { return s.document->name; })
      .def_property_readonly("description", [](const PyScene& s) { return s.document->description; })
      .def_property_readonly(
          "robot",
          [](const PyScene& s) { return PyRobot{std::shared_ptr<const Robot>(s.document, &s.document->robot)}; },
          "The scene's robot (it keeps the scene's data alive).")
      .def_property_readonly(
          "has_run", [](const PyScene& s) { return s.document->motion.has_value(); },
          "False for a bare robot, which has no path.")
      .def_property_readonly(
          "duration", [](const PyScene& s) { return documentDuration(*s.document); },
          "s: the time the path covers (0 for a bare robot).")
      .def_property_readonly(
          "display_time", [](const PyScene& s) { return s.document->display.time; },
          "s: the moment render() shows when t is not given.")
      .def_property_readonly(
          "initial_q", [](const PyScene& s) { return vectorArray(runOf(*s.document, "to start").initial_q); },
          "Where CLIK starts (rad or m).")
      .def(
          "with_changes",
          [](const PyScene& s, const py::kwargs& changes) { return withChanges(s, changes, "Scene.with_changes"); },
          "A new Scene with its run changed by the scene file's own keys, in SI units (rad, m): clik={...}\n"
          "changes the settings it names, path={...} and obstacles=[...] replace the scene's, initial={...}\n"
          "sets the start, e.g. scene.with_changes(clik={'method': 'transpose', 'gain': 500}).\n"
          "Raises ValueError naming the key at fault.")
      .def(
          "clik",
          [](const PyScene& s, const py::kwargs& overrides) {
            runOf(*s.document, "to run");
            if (py::len(overrides) == 0) return runClikOf(s.document);  // the scene's own run: nothing to read
            py::dict changes;
            changes["clik"] = overrides;
            return runClikOf(withChanges(s, changes, "Scene.clik").document);
          },
          "Runs CLIK along the path, with the scene file's clik keys as overrides (method, gain, dt, task,\n"
          "relax, damping, secondary, ...; SI units), e.g. scene.clik(method='transpose', gain=500). Gives a\n"
          "ClikRun: its errors, and its log one array per CSV column (run['t'], run['err_norm']). The\n"
          "interpreter's lock is released while it runs. Raises ValueError naming the key at fault.")
      .def(
          "render",
          [](const PyScene& s, std::optional<double> t, std::pair<int, int> size, std::optional<std::string> view,
             py::object q, std::vector<std::string> show, std::vector<std::string> hide, bool dark, int msaa) {
            return render(s, {t, size, std::move(view), std::move(q), std::move(show), std::move(hide), dark, msaa});
          },
          py::arg("t") = py::none(), py::arg("size") = std::pair<int, int>{1280, 720}, py::arg("view") = py::none(),
          py::arg("q") = py::none(), py::arg("show") = std::vector<std::string>{},
          py::arg("hide") = std::vector<std::string>{}, py::arg("dark") = false, py::arg("msaa") = 4,
          "The scene drawn headless through EGL (no display, no window system): an Image, shown as PNG in\n"
          "Jupyter. t: the moment of the run, s (default: the scene's display time); size: (width, height) px;\n"
          "view: 'orbit', 'top', 'side' or 'front'; q: the arm at these joints (rad, m) instead of the run;\n"
          "show / hide: view items (link-frames, base-frame, tool-frame, labels, grid, axes, meshes,\n"
          "workspace, path, waypoints, trace, obstacles, ellipsoid); dark: the dark theme.\n"
          "Raises RuntimeError naming the reason when there is no usable EGL device.")
      .def(
          "plot",
          [](const PyScene& s, std::vector<std::string> series, std::pair<int, int> size, bool log,
             std::optional<double> fit_from, float ui_scale, bool dark) {
            return plotRun(s, {std::move(series), size, log, fit_from, ui_scale, dark});
          },
          py::arg("series") = std::vector<std::string>{"err_norm"}, py::arg("size") = std::pair<int, int>{1280, 480},
          py::arg("log") = false, py::arg("fit_from") = py::none(), py::arg("ui_scale") = 1.0f, py::arg("dark") = false,
          "The app's plot of the run's log columns `series` (the CSV's names: q1, err_norm, x, ...) as SVG,\n"
          "shown by Jupyter: axes with units, a legend, joint limits as bands, the reason when the run\n"
          "diverged or stopped. log: logarithmic y axes; fit_from: fit the axes to the data after this time, s.")
      .def("__repr__", [](const PyScene& s) {
        return "<kinelab.Scene " + s.document->name + ": " + s.document->description + ">";
      });
  module.def("scenes", &sceneNames, "The built-in scenes' names.");
}

}  // namespace kinelab::python
