// The Python Scene's C++ side and what it hands out: a shared document (so a Robot taken from it,
// a run or a picture may outlive it), a CLIK run whose log columns are views into it, a rendered
// picture and an SVG plot.
#pragma once

#include <memory>
#include <string>

#include "clik.hpp"
#include "image.hpp"
#include "scene_document.hpp"

namespace kinelab::python {

struct PyScene {
  std::shared_ptr<const SceneDocument> document;
};

struct PyClikRun {
  std::shared_ptr<const ClikResult> result;
  std::shared_ptr<const SceneDocument> document;  ///< the scene it ran, its overrides applied
};

struct PyImage {
  std::shared_ptr<const Image> image;
};

struct PySvg {
  std::string text;
};

/// `document` (which must have a run) with CLIK run along its path, the interpreter's lock released.
PyClikRun runClikOf(const std::shared_ptr<const SceneDocument>& document);

/// Writes `bytes` to `path` all or nothing; raises FileNotFoundError for a folder that is not there.
void saveFile(const std::string& path, const std::string& bytes);

}  // namespace kinelab::python
