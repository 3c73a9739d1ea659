// Shared test helpers: seeded random configurations and matrix comparisons that print both sides.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "robot.hpp"
#include "file_error.hpp"

namespace kinelab::test {

/// Uniform joint values within the limits, from a seeded generator (a failure reproduces).
inline Eigen::VectorXd randomConfiguration(const Robot& robot, std::mt19937_64& rng) {
  Eigen::VectorXd q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joints()[i];
    q[i] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
  }
  return q;
}

/// gtest predicate: |a - b| <= tolerance entrywise; on failure prints a, b and a - b.
template <typename A, typename B>
::testing::AssertionResult matricesNear(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b,
                                        double tolerance) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << "sizes differ: " << a.rows() << "x" << a.cols() << " vs " << b.rows() << "x"
                                         << b.cols();
  const double worst = (a - b).cwiseAbs().maxCoeff();
  if (worst <= tolerance) return ::testing::AssertionSuccess();
  std::ostringstream out;
  out.precision(17);
  out << "largest difference " << worst << " > tolerance " << tolerance << "\nfirst:\n"
      << a << "\nsecond:\n"
      << b << "\ndifference:\n"
      << (a - b);
  return ::testing::AssertionFailure() << out.str();
}

inline const char* kPresets[] = {"seed-scara", "planar-2r", "puma560", "stanford", "panda"};

/// `text` with the first `from` replaced by `to`; a test failure when `from` is absent.
inline std::string replacedIn(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

/// The message of the FileError that `parse(text, file)` throws, or a test failure when it loads.
template <typename Parse>
std::string fileErrorOf(Parse&& parse, const std::string& text, const std::string& file) {
  try {
    parse(text, file);
  } catch (const FileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "loaded without an error:\n" << text;
  return "";
}

/// The message of the std::invalid_argument that `run()` throws, or "no error".
template <typename Run>
std::string invalidArgumentMessage(Run&& run) {
  try {
    run();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

#define EXPECT_CONTAINS(haystack, needle) EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

/// A file under tests/data.
inline std::string dataFile(const std::string& name) { return std::string(KINELAB_TEST_DATA) + "/" + name; }

}  // namespace kinelab::test
