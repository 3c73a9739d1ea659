// The documented range of every number a user gives Kinelab, in one table, so that a robot file,
// a scene file, the command line and the app check a value the same way and say the same thing.
// `kinelab help ranges` prints the table; the README lists it (a test keeps the two in step).
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string>

namespace kinelab {

struct NumberRange {
  const char* what;   ///< the quantity, e.g. "CLIK time step dt"
  const char* where;  ///< where it is given, e.g. "scene clik.dt, clik --dt"
  double lowest;
  double highest;
  bool lowest_excluded;  ///< (lowest, highest] instead of [lowest, highest]
  bool whole;            ///< whole numbers only
  const char* unit;      ///< SI unit ("" for a count)
};

/// The whole of `text` as a decimal number (an optional sign, "1e-3", "inf"), or nothing when any
/// of it is not one. Beyond double's range it is infinite (or zero for an underflow), so that the
/// caller's finiteness check names it.
std::optional<double> parseNumber(const std::string& text);

/// Empty when `value` lies in `range`; otherwise why not, e.g. "must be from 0 (excluded) to 1 s, got 5".
std::string rangeProblem(const NumberRange& range, double value);
/// Throws std::invalid_argument("WHAT must lie in ...") unless `value` lies in `range`: the models'
/// and paths' own check, for values that come from the app as well as from files.
void checkInRange(const NumberRange& range, double value, const std::string& what);
/// "(0, 1] s", "1 to 50,000,000", for messages and the documentation.
std::string rangeText(const NumberRange& range);
/// A number for messages: shortest form that reads back the same ("0.001", "4e+10", "1e+308").
std::string numberText(double value);
/// `value`, or 0 where it would print as "-0.0..." with `decimals` decimals (rounding's -1e-17 in
/// a value that is 0): for numbers shown, never for numbers kept.
inline double withoutNegativeZero(double value, int decimals) {
  return std::abs(value) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : value;
}
/// `value` held to a range of whole numbers (a window side, an image side): for values the app
/// itself keeps in range, where refusing would leave nothing to use.
inline int clampedToRange(int value, const NumberRange& range) {
  return value < range.lowest    ? static_cast<int>(range.lowest)
         : value > range.highest ? static_cast<int>(range.highest)
                                 : value;
}
/// A whole number with thousands separators ("50,000,000"); others as numberText.
std::string countText(double value);

namespace ranges {
// Robot files, the app's Robot panel, and joint values on the command line (after unit conversion).
inline constexpr NumberRange kLength{
    "a length", "robot and scene files, joint values, targets", -1e3, 1e3, false, false, "m"};
inline constexpr NumberRange kAngle{
    "an angle", "robot and scene files, joint values, orientations", -1e3, 1e3, false, false, "rad"};
inline constexpr NumberRange kMeshScale{"a mesh scale factor", "robot visuals[].scale", 0.0, 1e3, true, false, ""};
inline constexpr NumberRange kColourComponent{
    "a colour component", "robot visuals[].colour, URDF <color rgba>", 0.0, 1.0, false, false, ""};
// Scene files and the commands that run them.
inline constexpr NumberRange kWaypoints{"waypoints in a path", "scene path.waypoints", 2, 10'000, false, true, ""};
inline constexpr NumberRange kPathDuration{"a path's duration (a segment's, and all of them together)",
                                           "scene path.segments[].duration",
                                           0.0,
                                           3600.0,
                                           true,
                                           false,
                                           "s"};
inline constexpr NumberRange kCircleTurns{
    "a full circle's turns", "scene path.segments[].turns", 0.0, 100.0, true, false, ""};
inline constexpr NumberRange kAccelFraction{
    "a trapezoid's acceleration fraction", "scene path.segments[].accel_fraction", 0.0, 0.5, true, false, ""};
inline constexpr NumberRange kDt{"the CLIK time step dt", "scene clik.dt, clik --dt", 0.0, 1.0, true, false, "s"};
inline constexpr NumberRange kClikSteps{
    "CLIK steps (path duration / dt)", "scene clik.dt, clik --dt, the app's dt", 1, 1'000'000, false, true, ""};
inline constexpr NumberRange kClikLogValues{"CLIK log values (steps x columns; 2 per joint + about 20)",
                                            "scene clik.dt, clik --dt",
                                            1,
                                            40'000'000,
                                            false,
                                            true,
                                            ""};
inline constexpr NumberRange kGain{
    "a CLIK gain K (and K dt < 2)", "scene clik.gain, clik --gain", 0.0, 1e6, true, false, "1/s"};
inline constexpr NumberRange kDamping{
    "the damped least squares lambda", "scene clik.damping", 0.0, 100.0, true, false, "m"};
inline constexpr NumberRange kK0{
    "the null-space gain k0", "scene clik.secondary.k0, clik --k0", -1e6, 1e6, false, false, ""};
inline constexpr NumberRange kJointRateLimit{"a joint rate limit", "scene clik.joint_rate_limit", 0.0, 1e6, true, false,
                                             "rad/s or m/s"};
inline constexpr NumberRange kJointRateOverride{
    "a forced joint rate", "scene clik.rate_override.rate", -1e6, 1e6, false, false, "rad/s or m/s"};
inline constexpr NumberRange kDivergenceBound{
    "the divergence bound", "scene clik.divergence_bound", 0.0, 1e6, true, false, "m"};
inline constexpr NumberRange kObstacles{"obstacles in a scene", "scene obstacles", 0, 32, false, true, ""};
inline constexpr NumberRange kObstacleRadius{
    "an obstacle's radius", "scene obstacles[].radius", 0.0, 1e3, true, false, "m"};
inline constexpr NumberRange kTime{
    "a moment of a run (within its duration)", "scene display.time, render --time", 0.0, 3600.0, false, false, "s"};
inline constexpr NumberRange kViewDistance{
    "the camera's distance", "scene display.distance, render --distance", 0.0, 1e4, true, false, "m"};
inline constexpr NumberRange kViewSamples{
    "workspace samples in a view", "scene display.workspace_samples, render --samples", 1, 5'000'000, false, true, ""};
// The command line.
inline constexpr NumberRange kIkIterations{"numerical IK iterations", "ik --max-iter", 1, 100'000, false, true, ""};
inline constexpr NumberRange kWorkspaceSamples{"workspace samples (random or the grid's product)",
                                               "workspace -n, workspace --grid",
                                               1,
                                               50'000'000,
                                               false,
                                               true,
                                               ""};
inline constexpr NumberRange kWorkspaceWork{"workspace samples x joints (x 8 with --manipulability)",
                                            "workspace -n, --grid, the views' density",
                                            1,
                                            350'000'000,
                                            false,
                                            true,
                                            ""};
inline constexpr NumberRange kWorkspaceCsvPoints{
    "workspace points written as CSV (PLY takes all)", "workspace -o FILE.csv", 1, 10'000'000, false, true, ""};
inline constexpr NumberRange kSeed{"a random seed", "workspace --seed", 0, 2'147'483'647, false, true, ""};
inline constexpr NumberRange kImageSide{"an image side", "render --size, lesson --size", 16, 3840, false, true, "px"};
inline constexpr NumberRange kImagePixels{
    "pixels in one image (3840 x 2160)", "render --size, lesson --size", 256, 8'294'400, false, true, "px"};
inline constexpr NumberRange kLessonStep{
    "a lesson's step", "the page's ?step, lesson files' steps", 1, 200, false, true, ""};
inline constexpr NumberRange kTaskTolerance{
    "a lesson task's tolerance (in the answer's unit)", "lesson files' task.within", 0.0, 1e3, true, false, ""};
inline constexpr NumberRange kFrames{
    "frames rendered", "render --frames, render --bench, the page's ?bench", 1, 500, false, true, ""};
inline constexpr NumberRange kFramePixels{"pixels over all frames (frames x width x height)",
                                          "render --frames, --bench, --size",
                                          1,
                                          150'000'000,
                                          false,
                                          true,
                                          "px"};
inline constexpr NumberRange kVideoFps{"video frames per second", "render --fps", 1, 120, false, true, "1/s"};
inline constexpr NumberRange kVideoSpeed{"run seconds per video second", "render --speed", 0.01, 100, false, false, ""};
inline constexpr NumberRange kVideoFrames{
    "video frames (duration / speed x fps)", "render --video, --fps, --speed", 1, 36'000, false, true, ""};
inline constexpr NumberRange kVideoPixels{
    "pixels over a video's frames", "render --video, --fps, --speed, --size", 1, 25'000'000'000.0, false, true, "px"};
inline constexpr NumberRange kCloudOpacity{
    "the workspace's opacity", "render --cloud-opacity, the Workspace panel", 0.05, 1, false, false, ""};
inline constexpr NumberRange kPointSize{"a workspace point's size", "render --point-size", 1, 32, false, false, "px"};
inline constexpr NumberRange kUiScale{
    "the UI scale", "render --ui-scale, gui --ui-scale, settings", 0.5, 3, false, false, ""};
inline constexpr NumberRange kWindowSide{
    "a window side (8K at most)", "settings window_width, window_height", 240, 7680, false, true, "px"};
inline constexpr NumberRange kWindowPosition{"a window position (the desktop's screen coordinates)",
                                             "settings window_x, window_y",
                                             -32768,
                                             32767,
                                             false,
                                             true,
                                             "px"};
inline constexpr NumberRange kWindowFrames{
    "window frames before quitting (a test aid; without it the window runs until closed)",
    "gui --frames",
    1,
    600,
    false,
    true,
    ""};

/// Every range above, in the order the documentation lists them.
inline constexpr std::array<const NumberRange*, 43> kAll{&kLength,
                                                         &kAngle,
                                                         &kMeshScale,
                                                         &kColourComponent,
                                                         &kWaypoints,
                                                         &kPathDuration,
                                                         &kCircleTurns,
                                                         &kAccelFraction,
                                                         &kDt,
                                                         &kClikSteps,
                                                         &kClikLogValues,
                                                         &kGain,
                                                         &kDamping,
                                                         &kK0,
                                                         &kJointRateLimit,
                                                         &kJointRateOverride,
                                                         &kDivergenceBound,
                                                         &kObstacles,
                                                         &kObstacleRadius,
                                                         &kTime,
                                                         &kViewDistance,
                                                         &kViewSamples,
                                                         &kIkIterations,
                                                         &kWorkspaceSamples,
                                                         &kWorkspaceWork,
                                                         &kWorkspaceCsvPoints,
                                                         &kSeed,
                                                         &kImageSide,
                                                         &kImagePixels,
                                                         &kLessonStep,
                                                         &kTaskTolerance,
                                                         &kFrames,
                                                         &kFramePixels,
                                                         &kVideoFps,
                                                         &kVideoSpeed,
                                                         &kVideoFrames,
                                                         &kVideoPixels,
                                                         &kCloudOpacity,
                                                         &kPointSize,
                                                         &kUiScale,
                                                         &kWindowSide,
                                                         &kWindowPosition,
                                                         &kWindowFrames};
}  // namespace ranges

}  // namespace kinelab
