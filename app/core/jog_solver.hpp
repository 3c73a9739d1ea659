// The Cartesian jog's numerical IK, off the frame: a drag asks for the newest target every frame,
// and a solve (up to its iteration cap, from several starts when the target is out of reach) may
// take longer than a frame. The frame asks and takes the answer when it is in; a newer target
// replaces one not yet started. In the browser (no threads) the solve runs when the frame polls.
#pragma once

#include <Eigen/Geometry>
#include <future>
#include <memory>
#include <optional>

#include "numerical_ik.hpp"
#include "scene_document.hpp"

namespace kinelab {

struct JogAnswer {
  std::uint64_t robot_stamp = 0;  ///< of the robot it was solved for: an answer for an edited robot is stale
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  NumericalIkResult ik;
};

class JogSolver {
 public:
  JogSolver() = default;
  JogSolver(const JogSolver&) = delete;
  JogSolver& operator=(const JogSolver&) = delete;
  ~JogSolver();  ///< waits for a solve in progress (one solve: bounded by its iteration cap)

  /// Asks for `document`'s robot at `target`, starting from `initial`.
  void request(std::shared_ptr<const SceneDocument> document, const Eigen::Isometry3d& target, Eigen::VectorXd initial);
  /// The newest finished answer, once; starts the waiting request when nothing runs. Never blocks
  /// where there are threads.
  std::optional<JogAnswer> poll();
  /// True while a request is waiting or being solved.
  bool busy() const { return running_.valid() || waiting_.has_value(); }
  /// Blocks until every request so far is answered, and returns the newest answer (tests).
  std::optional<JogAnswer> wait();

 private:
  struct Request {
    std::shared_ptr<const SceneDocument> document;
    Eigen::Isometry3d target;
    Eigen::VectorXd initial;
  };
  void startWaiting();
  std::future<JogAnswer> running_;
  std::optional<Request> waiting_;
};

}  // namespace kinelab
