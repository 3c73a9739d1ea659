// kinelab.ClikRun: a CLIK run's summary and its log, one read-only array per CSV column (t, q1 ..,
// q1_dot .., x_d .., x .., err_x .., err_norm, manipulability, clearance), each a view into the
// log (no copy), which it keeps alive.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <sstream>

#include "array_views.hpp"
#include "bindings.hpp"
#include "csv_export.hpp"
#include "py_scene.hpp"
#include "scene_document.hpp"

namespace py = pybind11;

namespace kinelab::python {

PyClikRun runClikOf(const std::shared_ptr<const SceneDocument>& document) {
  const SceneMotion& motion = *document->motion;
  ClikResult result;
  {
    py::gil_scoped_release unlocked;
    result = runClik(document->robot, motion.path, motion.initial_q, motion.clik);
  }
  return {std::make_shared<const ClikResult>(std::move(result)), document};
}

namespace {

/// `columns` columns of the log from `first`, rows x columns (or rows alone for one column), read-only.
py::array_t<double> logView(const PyClikRun& run, std::size_t first, std::size_t columns, bool one_dimensional) {
  const ClikLog& log = run.result->log;
  const auto rows = static_cast<py::ssize_t>(log.rows);
  const auto row_bytes = static_cast<py::ssize_t>(log.columns.size() * sizeof(double));
  const double* start = log.values.data() + first;
  if (one_dimensional) return sharedView<double>({rows}, {row_bytes}, start, run.result);
  return sharedView<double>({rows, static_cast<py::ssize_t>(columns)}, {row_bytes, py::ssize_t{sizeof(double)}}, start,
                            run.result);
}

py::array_t<double> column(const PyClikRun& run, const std::string& name) {
  const int index = run.result->log.column(name);
  if (index < 0) {
    std::string names;
    for (const std::string& c : run.result->log.columns) names += (names.empty() ? "" : ", ") + c;
    throw py::key_error("the log has no column '" + name + "'; it has " + names);
  }
  return logView(run, static_cast<std::size_t>(index), 1, true);
}

std::string summary(const PyClikRun& run) {
  const ClikResult& r = *run.result;
  std::ostringstream out;
  out << "<kinelab.ClikRun " << run.document->name << ": " << clikSummary(run.document->motion->clik) << ", "
      << r.log.rows << " steps; after " << r.settle_time << " s max error " << r.max_error_after_settling << " m, RMS "
      << r.rms_error_after_settling << " m; final " << r.final_error << " m" << (r.diverged ? "; diverged" : "")
      << (r.stop_reason.empty() ? "" : "; stopped: " + r.stop_reason) << ">";
  return out.str();
}

}  // namespace

void bindClikRun(py::module_& module) {
  py::class_<PyClikRun>(module, "ClikRun",
                        "A CLIK run along a scene's path: its summary, and its log as one array per column, named as\n"
                        "the CSV log names them (run['t'], run['q1'], run['err_norm'], or run.err_norm). SI units.")
      .def_property_readonly(
          "columns", [](const PyClikRun& r) { return r.result->log.columns; }, "The log's column names, in order.")
      .def("__getitem__", &column, py::arg("name"),
           "Column `name` as a read-only (rows,) float64 view into the log (KeyError naming the columns).")
      .def("__contains__", [](const PyClikRun& r, const std::string& name) { return r.result->log.column(name) >= 0; })
      .def("__getattr__",
           [](const PyClikRun& r, const std::string& name) {
             if (r.result->log.column(name) < 0)
               throw py::attribute_error("ClikRun has no attribute or column '" + name + "'");
             return column(r, name);
           })
      .def(
          "__len__", [](const PyClikRun& r) { return r.result->log.rows; }, "The number of steps (log rows).")
      .def_property_readonly(
          "log", [](const PyClikRun& r) { return logView(r, 0, r.result->log.columns.size(), false); },
          "The whole log, (rows, columns), read-only, no copy.")
      .def_property_readonly(
          "q",
          [](const PyClikRun& r) { return logView(r, 1, static_cast<std::size_t>(r.document->robot.dof()), false); },
          "The joints at each step, (rows, n): the columns q1 .. qn (rad or m).")
      .def_property_readonly(
          "settle_time", [](const PyClikRun& r) { return r.result->settle_time; },
          "s: the initial transient the error figures leave out.")
      .def_property_readonly(
          "max_error", [](const PyClikRun& r) { return r.result->max_error_after_settling; },
          "m: the largest position error after the settle time.")
      .def_property_readonly(
          "rms_error", [](const PyClikRun& r) { return r.result->rms_error_after_settling; },
          "m: the RMS position error after the settle time.")
      .def_property_readonly(
          "final_error", [](const PyClikRun& r) { return r.result->final_error; }, "m")
      .def_property_readonly("diverged", [](const PyClikRun& r) { return r.result->diverged; })
      .def_property_readonly(
          "stop_reason", [](const PyClikRun& r) { return r.result->stop_reason; },
          "Why the run stopped before the path's end; '' when it ran the whole path.")
      .def_property_readonly("warnings", [](const PyClikRun& r) { return r.result->warnings; })
      .def_property_readonly(
          "method", [](const PyClikRun& r) { return std::string(clikMethodName(r.document->motion->clik.method)); })
      .def_property_readonly(
          "description", [](const PyClikRun& r) { return clikSummary(r.document->motion->clik); },
          "The CLIK that ran, e.g. 'transpose CLIK with K = 500/s, dt = 1 ms'.")
      .def(
          "save_csv",
          [](const PyClikRun& r, const std::string& path) {
            std::ostringstream csv;
            writeClikCsv(r.result->log, csv);
            saveFile(path, csv.str());
          },
          py::arg("path"), "Writes the log as `kinelab clik -o` does (all or nothing).")
      .def("__repr__", &summary);
}

}  // namespace kinelab::python
