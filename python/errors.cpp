// Kinelab's errors as Python's: the message kept whole (file:line: key: what), so a notebook
// shows what the command line would.
#include "errors.hpp"

#include "bindings.hpp"
#include "file_error.hpp"

namespace py = pybind11;

namespace kinelab::python {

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
    }
  });
}

}  // namespace kinelab::python
