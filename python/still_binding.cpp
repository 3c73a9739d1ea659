// kinelab.Image and kinelab.Svg: a rendered frame (RGBA pixels, PNG for Jupyter) and a plot (SVG
// text for Jupyter), each savable to a file.
#include <pybind11/numpy.h>

#include "array_views.hpp"
#include "atomic_file.hpp"
#include "bindings.hpp"
#include "errors.hpp"
#include "py_scene.hpp"
#include "render_options.hpp"

namespace py = pybind11;

namespace kinelab::python {

void saveFile(const std::string& path, const std::string& bytes) {
  try {
    checkWritableFolder(path);  // the command line's check, its message
  } catch (const std::runtime_error& e) {
    throw MissingFile(e.what());  // FileNotFoundError, as Python's own open() would raise
  }
  writeFileAtomically(path, bytes);
}

namespace {

/// The pixels as a (height, width, 4) uint8 view of the image, which the array keeps alive.
py::array_t<std::uint8_t> pixels(const PyImage& self) {
  const Image& image = *self.image;
  return sharedView<std::uint8_t>({image.height, image.width, 4}, {py::ssize_t{4} * image.width, 4, 1},
                                  image.rgba.data(), self.image);
}

py::bytes png(const PyImage& self) { return py::bytes(encodePng(*self.image)); }

}  // namespace

void bindStills(py::module_& module) {
  py::class_<PyImage>(module, "Image", "A rendered frame: RGBA pixels, shown as PNG by Jupyter.")
      .def_property_readonly(
          "width", [](const PyImage& i) { return i.image->width; }, "px")
      .def_property_readonly(
          "height", [](const PyImage& i) { return i.image->height; }, "px")
      .def_property_readonly("rgba", &pixels,
                             "(height, width, 4) uint8, rows top to bottom: a read-only view, no copy.")
      .def("png", &png, "The picture as a PNG file's bytes (RGB).")
      .def("_repr_png_", &png)
      .def(
          "save", [](const PyImage& i, const std::string& path) { saveFile(path, encodePng(*i.image)); },
          py::arg("path"), "Writes the PNG file (all or nothing).")
      .def("__repr__", [](const PyImage& i) {
        return "<kinelab.Image " + std::to_string(i.image->width) + "x" + std::to_string(i.image->height) + ">";
      });
  py::class_<PySvg>(module, "Svg", "A plot as an SVG document, shown by Jupyter.")
      .def_property_readonly(
          "text", [](const PySvg& s) { return s.text; }, "The SVG document.")
      .def("_repr_svg_", [](const PySvg& s) { return s.text; })
      .def(
          "save", [](const PySvg& s, const std::string& path) { saveFile(path, s.text); }, py::arg("path"),
          "Writes the SVG file (all or nothing).")
      .def("__repr__", [](const PySvg& s) { return "<kinelab.Svg, " + std::to_string(s.text.size()) + " bytes>"; });
}

}  // namespace kinelab::python
