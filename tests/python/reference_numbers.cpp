// The C++ library's own numbers for the Python tests to compare bit for bit: a robot's tool pose
// (row-major 4 x 4) and geometric Jacobian (row-major 6 x n) at q, as exact hexadecimal floats.
// Usage: kinelab_python_reference ROBOT q1 q2 ... qn
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "forward_kinematics.hpp"
#include "jacobian.hpp"
#include "robot_library.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s ROBOT q1 ... qn\n", argv[0]);
    return 2;
  }
  try {
    const kinelab::Robot robot = kinelab::loadRobot(argv[1]);
    Eigen::VectorXd q(argc - 2);
    for (int i = 2; i < argc; ++i) q[i - 2] = std::strtod(argv[i], nullptr);
    const Eigen::Matrix4d T = kinelab::forwardKinematics(robot, q).matrix();
    const kinelab::Matrix6Xd J = kinelab::geometricJacobian(robot, q);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) std::printf("%a\n", T(r, c));
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < J.cols(); ++c) std::printf("%a\n", J(r, c));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
