// Computing a document's results, part by part, reusing what an edit left unchanged.
#include "scene_results.hpp"

#include <future>

namespace kinelab {
namespace {

// Cells sized so that a cell of the reachable volume holds ~10 samples of a 100k cloud.
constexpr int kSurfaceCells = 40;

/// Runs `compute`; a failure other than a cancellation becomes one of `problems` (its message
/// names the file or the limit at fault).
template <class Compute>
void computePart(std::vector<std::string>& problems, Compute compute) {
  try {
    compute();
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {
    problems.push_back(e.what());
  }
}

/// Every kPreviewStride-th point (a spread-out subset whatever the cloud's order).
std::shared_ptr<const PointCloudData> previewOf(const PointCloudData& cloud) {
  auto preview = std::make_shared<PointCloudData>();
  for (std::size_t i = 0; i < cloud.positions.size(); i += kPreviewStride) {
    preview->positions.push_back(cloud.positions[i]);
    preview->colours.push_back(cloud.colours[i]);
  }
  return preview;
}

void computeWorkspace(const SceneDocument& d, SceneResults& r, const ComputeOptions& compute) {
  WorkspaceOptions options;
  options.samples = d.display.workspace_samples;
  options.manipulability = d.display.cloud_colouring == CloudColouring::Manipulability;
  options.nearest_limit = d.display.cloud_colouring == CloudColouring::NearestLimit;
  options.cancel = compute.cancel;
  if (compute.one_thread) options.threads = 1;
  auto cloud = std::make_shared<const WorkspaceCloud>(sampleWorkspace(d.robot, options));
  r.workspace = cloud;
  const CloudStyle style = d.display.options.cloud_style;
  if (style == CloudStyle::Surface) {
    r.workspace_surface = occupancySurface(*cloud, kSurfaceCells);
    return;
  }
  r.workspace_points = colourCloud(*cloud, d.display.cloud_colouring);
  if (style == CloudStyle::Boundary) r.workspace_points = boundaryPoints(*cloud, *r.workspace_points, kSurfaceCells);
  r.workspace_preview = previewOf(*r.workspace_points);
}

/// The meshes: the previous ones for the same robot; the same files placed on the new link
/// frames for another robot of the same load (a D-H edit, a convention change); else read.
void linkMeshes(const SceneDocument& d, const SceneResults* previous, SceneResults& r) {
  const bool same_load = previous && previous->document->stamps.loaded == d.stamps.loaded && previous->link_meshes;
  if (same_load && previous->document->stamps.robot == d.stamps.robot) {
    r.link_meshes = previous->link_meshes;
  } else if (same_load) {
    r.link_meshes = std::make_shared<const std::vector<LinkMesh>>(loadLinkMeshes(d.robot, previous->link_meshes.get()));
  } else if (d.display.options[ViewItem::Meshes] && !d.robot.visuals().empty()) {
    computePart(r.problems,
                [&] { r.link_meshes = std::make_shared<const std::vector<LinkMesh>>(loadLinkMeshes(d.robot)); });
  }
}

/// The parts that do not depend on the run: meshes, feasibility, workspace, reach.
void computeSideParts(const SceneDocument& d, const SceneResults* previous, SceneResults& r,
                      const ComputeOptions& compute) {
  const DocumentStamps* before = previous ? &previous->document->stamps : nullptr;
  const bool same_robot = before && before->robot == d.stamps.robot;
  linkMeshes(d, previous, r);
  if (same_robot) {
    r.derived_table = previous->derived_table;
  } else if (std::optional<DerivedTable> table = deriveTable(d.robot)) {
    r.derived_table = std::make_shared<const DerivedTable>(std::move(*table));
  }
  stopIfCancelled(compute.cancel);
  if (d.motion) {
    if (same_robot && before->path == d.stamps.path && previous->feasibility) {
      r.feasibility = previous->feasibility;
    } else {
      computePart(r.problems, [&] {
        r.feasibility = std::make_shared<const PathFeasibility>(
            checkPathFeasibility(d.robot, d.motion->path, 0.05, compute.cancel));
      });
    }
  }
  if (same_robot && before->workspace == d.stamps.workspace && previous->workspace) {
    r.workspace = previous->workspace;
    r.workspace_points = previous->workspace_points;
    r.workspace_preview = previous->workspace_preview;
    r.workspace_surface = previous->workspace_surface;
  } else if (d.display.options[ViewItem::Workspace]) {
    computePart(r.problems, [&] { computeWorkspace(d, r, compute); });
  }
  if (same_robot && previous->workspace == r.workspace)
    r.reach = previous->reach;
  else
    r.reach = reachBox(d.robot, r.workspace.get());
}

}  // namespace

SceneResults computeResults(std::shared_ptr<const SceneDocument> document, const SceneResults* previous,
                            const ComputeOptions& compute) {
  SceneResults r;
  r.stamp = freshStamp();
  r.document = std::move(document);
  const SceneDocument& d = *r.document;
  const DocumentStamps* before = previous ? &previous->document->stamps : nullptr;
  const bool same_run =
      before && before->robot == d.stamps.robot && before->path == d.stamps.path && before->clik == d.stamps.clik;
  if (same_run && previous->run) {
    r.run = previous->run;
    computeSideParts(d, previous, r, compute);
    return r;
  }
  // The side parts on a second thread meanwhile (they write only their own members of `r`).
  SceneResults side;
  auto side_work = std::async(compute.one_thread ? std::launch::deferred : std::launch::async,
                              [&] { computeSideParts(d, previous, side, compute); });
  std::vector<std::string> run_problems;
  std::exception_ptr failure;
  try {
    if (d.motion) {
      computePart(run_problems, [&] {
        std::shared_ptr<ClikResult> run = compute.run_storage ? compute.run_storage : std::make_shared<ClikResult>();
        runClik(d.robot, d.motion->path, d.motion->initial_q, d.motion->clik, *run, compute.cancel);
        r.run = std::move(run);
      });
    }
  } catch (...) {
    failure = std::current_exception();  // a cancellation: rethrown once the side has finished with `d`
  }
  // Deferred (one thread), the side parts run now, unless the run was cancelled: then they never
  // start. On their own thread they poll the same flag, and finish with `d` before it goes.
  if (failure && compute.one_thread) std::rethrow_exception(failure);
  side_work.get();
  if (failure) std::rethrow_exception(failure);
  const std::uint64_t stamp = r.stamp;
  std::shared_ptr<const SceneDocument> keep = r.document;
  std::shared_ptr<const ClikResult> run = r.run;
  r = std::move(side);
  r.stamp = stamp;
  r.document = std::move(keep);
  r.run = std::move(run);
  r.problems.insert(r.problems.begin(), run_problems.begin(), run_problems.end());
  return r;
}

}  // namespace kinelab
