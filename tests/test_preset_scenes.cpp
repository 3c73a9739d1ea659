// The built-in scenes of the presets: every preset has one, the pseudo-inverse scenes track their
// paths within 1e-6 m and 1e-6 rad RMS after the first 0.05 s, and each shows what it is for (the
// Stanford arm slides its prismatic joint, the Panda's null space pulls its joints to the middle,
// damped least squares lags where the planar arm stretches).
#include <gtest/gtest.h>

#include <cmath>

#include "clik.hpp"
#include "scene_file.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

struct Tracking {
  double position_rms = 0.0, orientation_rms = 0.0;  ///< m, rad: RMS over the rows after `from`
};

/// RMS of the position error norm and of the orientation error's norm (the rotation vector of
/// R_d R^T), straight from the log's columns.
Tracking trackingAfter(const ClikLog& log, double from) {
  const int ex = log.column("err_x"), erx = log.column("err_rx");
  double position = 0.0, orientation = 0.0;
  int rows = 0;
  for (int r = 0; r < log.rows; ++r) {
    if (log.time(r) < from) continue;
    for (int k = 0; k < 3; ++k) position += log.at(r, ex + k) * log.at(r, ex + k);
    if (erx >= 0)
      for (int k = 0; k < 3; ++k) orientation += log.at(r, erx + k) * log.at(r, erx + k);
    ++rows;
  }
  return {std::sqrt(position / rows), std::sqrt(orientation / rows)};
}

ClikResult run(const AuthoredScene& scene) {
  return runClik(scene.robot, scene.motion->path, scene.motion->initial_q, scene.motion->clik);
}

TEST(PresetScenes, EveryPresetHasABuiltInScene) {
  for (const char* preset : kPresets) {
    bool found = false;
    for (const std::string& name : sceneNames()) found |= loadScene(name).robot_reference == preset;
    EXPECT_TRUE(found) << preset;
  }
}

class PseudoInverseScenes : public ::testing::TestWithParam<const char*> {};

TEST_P(PseudoInverseScenes, TrackWithinAMicrometreAndAMicroradianAfterTheFirst50ms) {
  const AuthoredScene scene = loadScene(GetParam());
  ASSERT_EQ(scene.motion->clik.method, ClikMethod::PseudoInverse);
  const ClikResult result = run(scene);
  ASSERT_TRUE(result.stop_reason.empty()) << result.stop_reason;
  EXPECT_TRUE(result.violations.empty()) << "a joint left its limits";
  const Tracking tracking = trackingAfter(result.log, 0.05);
  EXPECT_LT(tracking.position_rms, 1e-6);
  EXPECT_LT(tracking.orientation_rms, 1e-6);
  EXPECT_EQ(scene.motion->path.hasOrientation(), result.log.column("err_rx") >= 0);
}

INSTANTIATE_TEST_SUITE_P(Presets, PseudoInverseScenes,
                         ::testing::Values("puma560-line", "panda-circle", "stanford-reach", "planar-2r-circle"));

TEST(PresetScenes, TheStanfordArmSlidesItsPrismaticJointOverHalfAMetre) {
  const AuthoredScene scene = loadScene("stanford-reach");
  const ClikLog log = run(scene).log;
  double lowest = 1e9, highest = -1e9;
  for (int r = 0; r < log.rows; ++r)
    lowest = std::min(lowest, log.joint(r, 2)), highest = std::max(highest, log.joint(r, 2));
  EXPECT_GT(highest - lowest, 0.5);
  EXPECT_NEAR(lowest, 0.3855, 1e-3);  // at P0: sqrt(|wrist - shoulder|^2 - d2^2)
}

TEST(PresetScenes, ThePandasNullSpaceKeepsItsJointsNearerTheMiddleOfTheirRanges) {
  AuthoredScene scene = loadScene("panda-circle");
  ASSERT_EQ(scene.motion->clik.secondary, SecondaryObjective::JointLimits);
  // The objective's own measure (Siciliano eq. 3.55): the mean squared distance from the middle
  // over each range, averaged over the run; from the swung-aside start the objective must lower
  // it well below what k0 = 0 leaves.
  const auto spread = [&](const ClikLog& log) {
    double sum = 0.0;
    for (int r = 0; r < log.rows; ++r)
      for (int j = 0; j < scene.robot.dof(); ++j) {
        const Joint& joint = scene.robot.joints()[j];
        const double x = (log.joint(r, j) - 0.5 * (joint.lower + joint.upper)) / (joint.upper - joint.lower);
        sum += x * x;
      }
    return sum / log.rows;
  };
  const double with_objective = spread(run(scene).log);
  scene.motion->clik.k0 = 0.0;
  const double without = spread(run(scene).log);
  EXPECT_LT(with_objective, 0.5 * without);  // 0.075 against 0.19 when written
}

TEST(PresetScenes, DampedLeastSquaresLagsWhereThePlanarArmStretches) {
  const Tracking pseudo_inverse = trackingAfter(run(loadScene("planar-2r-circle")).log, 0.05);
  const Tracking damped = trackingAfter(run(loadScene("planar-2r-circle-dls")).log, 0.05);
  EXPECT_GT(damped.position_rms, 20.0 * pseudo_inverse.position_rms);
  EXPECT_LT(damped.position_rms, 1e-3) << "it still follows the circle";
}

}  // namespace
}  // namespace kinelab::test
