// Where the app's exports go: a folder the user types (absolute, shown in full), a file stem, and
// for screenshots the next free number, so repeated presses of P never overwrite a picture.
#pragma once

#include <string>

namespace kinelab {

struct ExportPlace {
  std::string folder;            ///< where exports go; relative folders are taken from the working directory
  std::string stem = "kinelab";  ///< the start of every exported file's name
};

/// "FOLDER/STEM-WHAT.EXT" as an absolute path, e.g. ".../kinelab-clik.csv" for ("clik", ".csv").
std::string exportPath(const ExportPlace& place, const std::string& what, const std::string& extension);

/// "FOLDER/STEM-WHAT-001.EXT", or the first number from 001 to 9999 no file has yet.
/// Throws std::runtime_error when all are taken.
std::string numberedExportPath(const ExportPlace& place, const std::string& what, const std::string& extension);

/// Empty when exports can go to the place's folder; else why not ("no folder /x/y").
std::string exportFolderProblem(const ExportPlace& place);

}  // namespace kinelab
