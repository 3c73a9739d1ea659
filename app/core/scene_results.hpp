// What is computed from a document: the CLIK run, the path's feasibility, the workspace cloud (as
// points or a surface), the link meshes and the reach box. One function computes it; the parts
// are immutable and shared, so results for an edit reuse every part the edit did not touch.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scene_document.hpp"
#include "cancellation.hpp"
#include "derived_table.hpp"
#include "link_meshes.hpp"
#include "path_feasibility.hpp"

namespace kinelab {

struct SceneResults {
  /// Unique to these results (freshStamp): caches of what is drawn from them key on it, never on
  /// their address, which a later set may reuse.
  std::uint64_t stamp = 0;
  std::shared_ptr<const SceneDocument> document;             ///< what they were computed from
  std::shared_ptr<const std::vector<LinkMesh>> link_meshes;  ///< null: not loaded (hidden, or none)
  std::shared_ptr<const PathFeasibility> feasibility;
  std::shared_ptr<const ClikResult> run;
  std::shared_ptr<const WorkspaceCloud> workspace;
  std::shared_ptr<const PointCloudData> workspace_points;  ///< the points and boundary styles
  std::shared_ptr<const PointCloudData>
      workspace_preview;                                  ///< every kPreviewStride-th of them, for the frames of a drag
  std::shared_ptr<const TriangleMesh> workspace_surface;  ///< the surface style
  Eigen::AlignedBox3d reach;                              ///< for framing and the floor grid
  /// A robot without a D-H table of its own: one derived for the Robot panel (null otherwise).
  std::shared_ptr<const DerivedTable> derived_table;
  /// Why parts could not be computed (an unreadable mesh file, a workspace too large to sample),
  /// each message naming the file or limit at fault; the other parts are there.
  std::vector<std::string> problems;
};

/// Points of the cloud a drag's frames draw: a drag redraws the view every frame, and on a software
/// rasteriser 20k points cost about as much as the rest of the view.
inline constexpr int kPreviewStride = 4;

struct ComputeOptions {
  std::shared_ptr<ClikResult> run_storage;  ///< the run goes here when given (its log's memory is reused)
  const CancelFlag* cancel = nullptr;       ///< set: the computation throws Cancelled
  /// One thread for everything, so that the app's frame keeps the other cores; else CLIK on this
  /// thread while the feasibility check, the workspace and the meshes share the others.
  bool one_thread = false;
};

/// The results of `document`, reusing the parts of `previous` (which may be null) whose inputs
/// have the same stamps. Throws Cancelled soon after `options.cancel` is set (every part polls it);
/// any other failure is one of `problems`.
SceneResults computeResults(std::shared_ptr<const SceneDocument> document, const SceneResults* previous,
                            const ComputeOptions& options = {});

}  // namespace kinelab
