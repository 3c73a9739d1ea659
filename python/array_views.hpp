// NumPy arrays in and out: configurations read where they lie (row-major float64, no copy when the
// caller's array already is), results written straight into new arrays or handed over with the
// vector that holds them, so that an array outlives the robot it came from.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace kinelab::python {

/// `value` as a C-contiguous float64 array (a copy only when it is not one already). Throws
/// TypeError naming `what` for None or what is not numbers.
pybind11::array_t<double, pybind11::array::c_style> numbers(const pybind11::handle& value, const char* what);

/// q as the library reads it: one configuration (shape (n,)) or a batch (shape (N, n)).
struct Configurations {
  pybind11::array_t<double, pybind11::array::c_style> array;  ///< keeps `data` alive
  const double* data = nullptr;
  std::size_t count = 0;
  bool batch = false;
};
/// `q` (any array-like of numbers) as configurations of `dof` joints of `robot_name`. Throws
/// TypeError for what is not numbers, ValueError for a shape that is not (dof,) or (N, dof).
Configurations configurations(const pybind11::handle& q, int dof, const std::string& robot_name);

/// A new float64 array of `shape`, uninitialised, for the library to fill.
pybind11::array_t<double> newArray(const std::vector<pybind11::ssize_t>& shape);

/// `values` moved into an array of `shape` (of scalars T, which each Element holds packed) that owns
/// them: no copy.
template <typename T, typename Element>
pybind11::array_t<T> arrayOwning(std::vector<Element>&& values, const std::vector<pybind11::ssize_t>& shape) {
  auto* held = new std::vector<Element>(std::move(values));
  pybind11::capsule owner(held, [](void* p) { delete static_cast<std::vector<Element>*>(p); });
  return pybind11::array_t<T>(shape, reinterpret_cast<const T*>(held->data()), owner);
}

/// A read-only array of `shape` and `strides` (bytes) over `data`, which `owner` holds: the array
/// keeps it alive (the same data may be shared by other views, so none may write).
template <typename T, typename Owner>
pybind11::array_t<T> sharedView(const std::vector<pybind11::ssize_t>& shape,
                                const std::vector<pybind11::ssize_t>& strides, const T* data,
                                const std::shared_ptr<const Owner>& owner) {
  auto* held = new std::shared_ptr<const Owner>(owner);
  pybind11::capsule keep(held, [](void* p) { delete static_cast<std::shared_ptr<const Owner>*>(p); });
  pybind11::array_t<T> view(shape, strides, data, keep);
  view.attr("setflags")(pybind11::arg("write") = false);
  return view;
}

/// A (4, 4) array-like as a rigid transform. Throws ValueError naming what is wrong: the shape, a
/// value that is not finite, a last row other than (0, 0, 0, 1), a rotation part that is not one.
Eigen::Isometry3d rigidTransform(const pybind11::handle& T);

/// An Eigen vector as a new 1-D array.
pybind11::array_t<double> vectorArray(const Eigen::VectorXd& v);

}  // namespace kinelab::python
