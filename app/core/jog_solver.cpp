// The jog's numerical IK on a thread of its own: at most one solve runs, the newest request waits.
#include "jog_solver.hpp"

namespace kinelab {
namespace {

#ifdef __EMSCRIPTEN__
constexpr std::launch kSolveLaunch = std::launch::deferred;  // the page has no threads (web/README.md)
#else
constexpr std::launch kSolveLaunch = std::launch::async;
#endif

bool ready(const std::future<JogAnswer>& solve) {
  return solve.wait_for(std::chrono::seconds(0)) != std::future_status::timeout;  // deferred: "ready" to run here
}

}  // namespace

JogSolver::~JogSolver() {
  if (running_.valid()) running_.wait();
}

void JogSolver::request(std::shared_ptr<const SceneDocument> document, const Eigen::Isometry3d& target,
                        Eigen::VectorXd initial) {
  waiting_ = Request{std::move(document), target, std::move(initial)};
  if (!running_.valid()) startWaiting();
}

void JogSolver::startWaiting() {
  Request r = std::move(*waiting_);
  waiting_.reset();
  running_ = std::async(kSolveLaunch, [r = std::move(r)] {
    NumericalIkOptions options;
    options.initial = r.initial;
    return JogAnswer{r.document->stamps.robot, r.target, solveIkNumerical(r.document->robot, r.target, options)};
  });
}

std::optional<JogAnswer> JogSolver::poll() {
  std::optional<JogAnswer> answer;
  if (running_.valid() && ready(running_)) answer = running_.get();
  // A drag's answers are shown as they come, each a step behind the newest target at most.
  if (!running_.valid() && waiting_) startWaiting();
  return answer;
}

std::optional<JogAnswer> JogSolver::wait() {
  std::optional<JogAnswer> answer;
  while (running_.valid()) {
    answer = running_.get();
    if (waiting_) startWaiting();
  }
  return answer;
}

}  // namespace kinelab
