// Where a URDF's mesh references point: package://NAME/REST through the package folders the user
// gives and ROS_PACKAGE_PATH (as ROS resolves them), file:// URIs, and paths relative to the URDF.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace kinelab {

/// The folders to search for package://NAME/...: `given` (from --package-path) first, then the
/// entries of $ROS_PACKAGE_PATH; `colon_list` splits "a:b:c" as ROS does.
std::vector<std::string> packageSearchPath(const std::vector<std::string>& given);
std::vector<std::string> splitColonList(const std::string& colon_list);

/// The existing file `uri` names, or none. package://NAME/REST is looked for as DIR/NAME/REST and,
/// where DIR is itself the package NAME, as DIR/REST, for each DIR of `search`; then relative to
/// the URDF: in the URDF's folder and its ancestors, as REST or under a folder NAME (a package
/// laid out as NAME/urdf/arm.urdf beside NAME/meshes/). file:///abs is the absolute path; any other
/// path is relative to the URDF's folder.
std::optional<std::string> resolveMeshUri(const std::string& uri, const std::string& urdf_file,
                                          const std::vector<std::string>& search);

}  // namespace kinelab
