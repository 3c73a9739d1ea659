// Reading configurations and transforms from NumPy, checked with messages that name the shape
// expected; writing arrays for the results.
#include "array_views.hpp"

#include <cmath>
#include <sstream>

#include "rigid_transform.hpp"

namespace py = pybind11;

namespace kinelab::python {
namespace {

std::string shapeText(const py::array& a) {
  std::ostringstream out;
  out << '(';
  for (py::ssize_t i = 0; i < a.ndim(); ++i) out << (i ? ", " : "") << a.shape(i);
  out << (a.ndim() == 1 ? ",)" : ")");
  return out.str();
}

}  // namespace

py::array_t<double, py::array::c_style> numbers(const py::handle& value, const char* what) {
  if (value.is_none()) throw py::type_error(std::string(what) + " must be numbers (an array or a list), not None");
  auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!array) {
    PyErr_Clear();
    throw py::type_error(std::string(what) + " must be numbers (an array or a list), not " +
                         std::string(py::str(py::type::handle_of(value).attr("__name__"))));
  }
  return array;
}

Configurations configurations(const py::handle& q, int dof, const std::string& robot_name) {
  Configurations c;
  // An array that already is row-major float64 is taken as it is: this check costs a tenth of
  // what converting through numbers() does, and a single fk(q) is mostly such costs.
  using Exact = py::array_t<double, py::array::c_style>;
  c.array = py::isinstance<Exact>(q) ? py::reinterpret_borrow<Exact>(q) : numbers(q, "q");
  const py::array& a = c.array;
  const auto n = static_cast<py::ssize_t>(dof);
  const bool single = a.ndim() == 1 && a.shape(0) == n;
  const bool batch = a.ndim() == 2 && a.shape(1) == n;
  if (!single && !batch)
    throw py::value_error("q has shape " + shapeText(a) + "; " + robot_name + " takes " + std::to_string(dof) +
                          " joint values: shape (" + std::to_string(dof) + ",), or (N, " + std::to_string(dof) +
                          ") for N configurations");
  c.data = c.array.data();
  c.count = batch ? static_cast<std::size_t>(a.shape(0)) : 1;
  c.batch = batch;
  return c;
}

py::array_t<double> newArray(const std::vector<py::ssize_t>& shape) { return py::array_t<double>(shape); }

Eigen::Isometry3d rigidTransform(const py::handle& T) {
  const auto array = numbers(T, "T");
  if (array.ndim() != 2 || array.shape(0) != 4 || array.shape(1) != 4)
    throw py::value_error("T has shape " + shapeText(array) + "; a pose is a (4, 4) homogeneous transform");
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      m(r, c) = array.at(r, c);
      if (!std::isfinite(m(r, c)))
        throw py::value_error("T[" + std::to_string(r) + ", " + std::to_string(c) + "] is not a finite number");
    }
  if (m.row(3) != Eigen::RowVector4d(0, 0, 0, 1))
    throw py::value_error("T's last row must be [0, 0, 0, 1] (a homogeneous transform)");
  if (const std::string defect = rotationDefect(m.topLeftCorner<3, 3>()); !defect.empty())
    throw py::value_error("T's upper-left 3 x 3 is not a rotation: " + defect);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  // The nearest exact rotation: a pose printed to a few digits is nearly orthonormal, and the
  // solvers, given it exactly, answer to rounding.
  pose.linear() = Eigen::Quaterniond(Eigen::Matrix3d(m.topLeftCorner<3, 3>())).normalized().toRotationMatrix();
  pose.translation() = m.topRightCorner<3, 1>();
  return pose;
}

py::array_t<double> vectorArray(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

}  // namespace kinelab::python
