// The one way to a Scene: from a document's results (which carry the document they were computed
// from, so a picture never mixes an edit with the results of the one before) and a view.
#pragma once

#include <vector>

#include "dh_construction.hpp"
#include "view_state.hpp"
#include "scene.hpp"

namespace kinelab {

/// Points of what the view shows (the arm's frames with room for bodies, its meshes, the path,
/// obstacles, the workspace's box when shown): what cameras frame.
std::vector<Eigen::Vector3d> contentPoints(const SceneResults& results, const ViewState& view);

/// The camera `choice` asks for, framed on contentPoints() at this aspect ratio (width / height),
/// in the part of a view `view_height` px high that the caption leaves free.
Camera cameraFor(const SceneResults& results, const ViewState& view, const CameraChoice& choice, double aspect,
                 double view_height);

/// How much of the content a frame draws: all of it, or a preview for the frames of a drag (a
/// kPreviewStride-th of the workspace points) that the next still frame replaces.
enum class SceneDetail { Full, Preview };

/// The D-H construction's rows at q, on the table `shown` asks for: the robot's own in that
/// convention, else its table moved into it, else one derived by common normals (as `kinelab
/// convert` derives it). Throws as withPrimaryDescription where no table derives.
std::vector<DhConstructionStep> constructionSteps(const Robot& robot, const ViewState::Construction& shown,
                                                  const Eigen::VectorXd& q);

/// The Scene of one frame.
Scene frameScene(const SceneResults& results, const ViewState& view, SceneDetail detail = SceneDetail::Full);

}  // namespace kinelab
