// Pieces the file writers share: numbers that read back exactly, transforms in m and degrees, and a
// whole robot as a robot file's map (also what a scene file holds inline). yaml-cpp's emitter
// quotes and escapes whatever a name holds; only io/ sees it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <initializer_list>
#include <string>

#include "display_settings.hpp"
#include "robot.hpp"
#include "scene_file.hpp"

namespace kinelab::emit {

/// The shortest text that reads back as exactly this double (and 0 for -0), for a plain scalar
/// (the emitter's own doubles carry 17 digits: 0.1 would read 0.10000000000000001).
std::string number(double value);
/// An angle in degrees: the shortest text that the readers' degree conversion (x pi/180) turns back
/// into exactly `radians` ("90" for pi/2, where radToDeg would give 89.99999999999999).
std::string degrees(double radians);
/// [a, b, c] in flow style.
void numbers(YAML::Emitter& out, std::initializer_list<double> values);
/// [a, b, c] in flow style, each an angle in degrees.
void angles(YAML::Emitter& out, std::initializer_list<double> radians);
void point(YAML::Emitter& out, const Eigen::Vector3d& p);
/// {translation: [x, y, z], rpy: [roll, pitch, yaw]} in m and degrees.
void transform(YAML::Emitter& out, const Eigen::Isometry3d& T);
/// The robot as a robot file's map (angles in degrees, lengths in m) in its primary description:
/// dh, ets or screws. Mesh paths are written relative to `folder`.
void robot(YAML::Emitter& out, const Robot& robot, const std::string& folder);
/// `display:` as a scene file has it (the camera, every view item shown or hidden, the cloud), and
/// its time when `with_time` (a scene's; a bare robot has no run). In scene_file_writer.cpp.
void display(YAML::Emitter& out, const DisplaySettings& d, bool with_time);
/// A run's `initial:` (as its q), `path:`, `clik:` and `obstacles:`, as a scene file has them. Over
/// `base` (a lesson step's subject's run, which a reader changes by them), what the run no longer
/// has of the base's is written too: no secondary objective, no obstacles. Throws
/// std::invalid_argument for what the keys cannot take away (a settle time, joint rate limits, a
/// rate override). In scene_file_writer.cpp.
void motion(YAML::Emitter& out, const Robot& robot, const SceneMotion& motion, const SceneMotion* base);
/// The emitter's text with a final newline; throws std::logic_error when it went wrong.
std::string finished(const YAML::Emitter& out, const char* writer);

}  // namespace kinelab::emit
