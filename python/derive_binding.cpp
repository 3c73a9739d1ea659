// Robot._derive: the derivation `kinelab derive --what all` writes, in its three forms (the JSON of
// SymPy-readable strings, the steps' LaTeX with their titles, the text), for kinelab.Derivation.
#include <pybind11/stl.h>

#include <sstream>

#include "bindings.hpp"
#include "derivation_steps.hpp"
#include "derivation_writer.hpp"
#include "errors.hpp"
#include "py_robot.hpp"

namespace py = pybind11;

namespace kinelab::python {
namespace {

symbolic::DerivationRequest requestOf(const Robot& robot, const py::object& keep,
                                      const std::optional<std::string>& description,
                                      const std::optional<std::string>& convention) {
  symbolic::DerivationRequest r;
  r.analytical = r.ik = true;  // every part, as --what all
  if (description) r.description = choiceOf(kDescriptionKindNames, *description, "description");
  if (convention) {
    r.convention = choiceOf(kDhConventionNames, *convention, "convention");
    if (r.description.value_or(robot.primary()) != DescriptionKind::DenavitHartenberg)
      throw py::value_error("convention chooses a D-H table's: it goes with a D-H robot or description='dh'");
  }
  if (keep.is_none()) return r;
  if (py::isinstance<py::str>(keep)) {  // "all", or one name
    const std::string text = keep.cast<std::string>();
    if (text == "all")
      r.keep_all = true;
    else
      r.keep.push_back(text);
    return r;
  }
  try {
    r.keep = keep.cast<std::vector<std::string>>();
  } catch (const py::cast_error&) {
    throw py::type_error("keep: parameter names (['a1', 'alpha2']) or 'all'");
  }
  return r;
}

py::dict derivation(const PyRobot& self, const py::object& keep, const std::optional<std::string>& description,
                    const std::optional<std::string>& convention, bool abbreviate) {
  const symbolic::DerivationRequest request = requestOf(*self.robot, keep, description, convention);
  const DerivationParts parts{true, true, true, true};
  std::string json, text;
  std::vector<DerivationStep> steps;
  {
    py::gil_scoped_release unlocked;  // a six-joint arm's IK and determinant take a while
    symbolic::Derivation d = [&] {
      try {
        return symbolic::derive(*self.robot, request);
      } catch (const symbolic::KeepError& e) {
        throw py::value_error(std::string("keep: ") + e.what());
      }
    }();
    json = jsonText(derivationJson(parts, d));  // SymPy's entries are never abbreviated
    d.fk.names.abbreviate = abbreviate;
    std::ostringstream out;
    printDerivationText(out, parts, d);
    text = out.str();
    steps = derivationSteps(parts, d);
  }
  py::list step_list;
  for (const DerivationStep& step : steps)
    if (step.kind != StepKind::ReportNote)  // the report's printouts are the panel's
      step_list.append(py::make_tuple(step.title, step.latex, step.note));
  py::dict out;
  out["json"] = json;
  out["text"] = text;
  out["steps"] = step_list;
  return out;
}

}  // namespace

void bindDerive(py::module_& module) {
  py::object robot = module.attr("Robot");
  robot.attr("_derive") = py::cpp_function(&derivation, py::name("_derive"), py::is_method(robot),
                                           py::arg("keep") = py::none(), py::arg("description") = py::none(),
                                           py::arg("convention") = py::none(), py::arg("abbreviate") = false);
}

}  // namespace kinelab::python
