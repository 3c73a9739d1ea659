// Kinelab's errors as Python's: the message kept whole (file:line: key: what), so a notebook
// shows what the command line would.
#include "errors.hpp"

#include <filesystem>

#include "bindings.hpp"
#include "file_error.hpp"
#include "robot_library.hpp"
#include "usage_error.hpp"

namespace py = pybind11;

namespace kinelab::python {

void requireFileIfPath(const std::string& name_or_path, const std::string& what) {
  std::error_code error;
  if (namesFilePath(name_or_path) && !std::filesystem::exists(name_or_path, error))
    throw MissingFile("no " + what + " file " + name_or_path);
}

void bindErrors(py::module_&) {
  // std::invalid_argument is pybind11's ValueError already; FileError is a std::runtime_error,
  // which it would make a RuntimeError.
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const MissingFile& e) {
      PyErr_SetString(PyExc_FileNotFoundError, e.what());
    } catch (const FileError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const UsageError& e) {  // what was asked for cannot be done (a size too large)
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
}

}  // namespace kinelab::python
