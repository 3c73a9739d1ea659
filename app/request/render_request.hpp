// What to render, how big, when, from where and showing what: `kinelab render`'s request (parsed
// in cli/render_options.hpp; the golden-image tests parse their cases with the same function), and
// how it applies over a loaded document and view.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "urdf_file.hpp"
#include "view_state.hpp"

namespace kinelab {

struct RenderRequest {
  std::string subject;  ///< a scene or robot, by name or path
  UrdfOptions urdf;     ///< how a URDF subject is read (--tip, --package-path)
  std::string output;   ///< PNG path; with frames > 1 the frame number goes before ".png"
  int width = 1280, height = 720;
  int msaa = 4;  ///< samples per pixel (Mesa's llvmpipe resolves them deterministically)
  std::optional<double> time;
  std::optional<std::vector<double>> q;  ///< as typed: SI, or degrees for revolute joints with `degrees`
  bool degrees = false;
  std::optional<ViewKind> camera;
  std::optional<Projection> projection;
  std::optional<CloudColouring> cloud_colour;
  std::optional<CloudStyle> cloud_style;
  std::optional<double> azimuth_deg, elevation_deg, distance;
  std::optional<Eigen::Vector3d> target;  ///< m, the point the camera looks at
  std::vector<ViewItem> show, hide;
  std::optional<long> workspace_samples;
  std::optional<float> point_size;
  std::optional<float> cloud_opacity;
  int frames = 1;      ///< an image sequence over the run
  std::string video;   ///< an H.264 MP4 of the run here instead of images
  int fps = 30;        ///< video frames per second
  double speed = 1.0;  ///< run seconds per video second
  int bench = 0;       ///< render this many frames and report frame times instead of writing images
  bool ui = false;     ///< the interactive app's whole frame, panels included
  float ui_scale = 1.0f;
  bool presentation = false;            ///< with ui: the app in presentation mode (--fullscreen)
  bool dark = false;                    ///< the dark theme (--dark): the view's surroundings, and the panels with ui
  std::optional<CaptionStyle> caption;  ///< --caption (a still says everything, the app one line)
  std::optional<CaptionCorner> caption_corner;  ///< --caption-corner
  std::string edit;                             ///< with --ui --bench: "dh" or "gain", changed every frame
};

/// The request's choices over a loaded document's display settings (camera, view items, cloud) and
/// its view (time; q, which the arm then shows instead of the run). Throws UsageError for a q of
/// the wrong length or a time outside the run.
void applyRequest(const RenderRequest& request, SceneDocument& document, ViewState& view);

}  // namespace kinelab
