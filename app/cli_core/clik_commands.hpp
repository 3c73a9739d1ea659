// The command-line front end's path commands: clik (run a scene's CLIK, write its log) and scenes.
#pragma once

#include <ostream>

#include "command_line.hpp"
#include "scene_file.hpp"
#include "workspace.hpp"

namespace kinelab {

/// `kinelab clik SCENE ...` read and checked (the scene loaded, the options applied), not yet run.
struct ClikRequest {
  AuthoredScene scene;
  std::string output;  ///< CSV log path, or empty
  bool json = false;
};
/// Throws UsageError (or FileError for the scene) for anything the run would not accept.
ClikRequest parseClikRequest(const CommandLine& line);
int runClikCommand(const CommandLine& line, std::ostream& out);

int runScenes(const CommandLine& line, std::ostream& out);

/// `kinelab workspace ROBOT|SCENE [-n N | --grid a,b,c] -o FILE.ply|FILE.csv` read and checked.
struct WorkspaceRequest {
  Robot robot;
  WorkspaceOptions options;
  std::string output;
};
WorkspaceRequest parseWorkspaceRequest(const CommandLine& line);
int runWorkspace(const CommandLine& line, std::ostream& out);

/// The help text of clik, workspace, scenes (`kinelab help COMMAND`), or null for another command.
const char* clikCommandHelp(const std::string& command);

}  // namespace kinelab
