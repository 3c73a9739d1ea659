// Symbolic derivation benchmarks: each preset's pose and geometric Jacobian multiplied out (and
// written as the text the panel and `kinelab derive` show), against SymPy's product and trigsimp
// of the same pose, whose times tests/symbolic/sympy_reference.py records in
// tests/symbolic/reference/PRESET.json when it regenerates them (on this machine, ideally: the
// ratio is only meaningful there). Run on a Release build: build/kinelab-symbolic-bench
// [--benchmark_repetitions=5]; at the end it prints SymPy's time over Kinelab's median.
#include <benchmark/benchmark.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "derivation.hpp"
#include "robot_library.hpp"

namespace kinelab {
namespace {

constexpr const char* kPresets[] = {"seed-scara", "planar-2r", "puma560", "stanford", "panda"};

/// The pose and the Jacobian as the panel needs them: derived, angle sums written, as text.
std::size_t deriveAndWrite(const Robot& robot) {
  const symbolic::Derivation d = symbolic::derive(robot, symbolic::DerivationRequest{}.withoutDeterminant());
  std::size_t characters = 0;
  for (const auto& row : d.fk.tool.m)
    for (const symbolic::Polynomial& p : row) characters += symbolic::text(p.withAngleSums(), d.fk.names).size();
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < d.robot.dof(); ++c)
      characters += symbolic::text(d.jacobian.entry(r, c).withAngleSums(), d.fk.names).size();
  return characters;
}

void BM_DerivePoseAndJacobian(benchmark::State& state, const char* preset) {
  const Robot robot = loadRobot(preset);
  for (auto _ : state) benchmark::DoNotOptimize(deriveAndWrite(robot));
}

double sympySeconds(const std::string& preset) {
  std::ifstream file(std::string(KINELAB_SOURCE_DIR) + "/tests/symbolic/reference/" + preset + ".json");
  const nlohmann::json reference = nlohmann::json::parse(file, nullptr, false);
  if (reference.is_discarded()) return 0.0;
  return reference.value("product_s", 0.0) + reference.value("trigsimp_s", 0.0);
}

/// SymPy's recorded time over this run's median (or mean) of each preset.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const bool summary = run.run_type == Run::RT_Aggregate;
      if (summary && run.aggregate_name != "median") continue;
      const std::string name = run.benchmark_name();
      const std::string preset = name.substr(name.find('/') + 1, name.find('_', name.find('/')) - name.find('/') - 1);
      seconds_[preset] = run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nSymPy (product + trigsimp of the pose, recorded) / Kinelab (pose and Jacobian, as text):\n");
    for (const auto& [preset, seconds] : seconds_)
      if (const double sympy = sympySeconds(preset); sympy > 0.0)
        std::printf("  %-11s Kinelab %9.3f ms  SymPy %8.2f s  ratio %8.0f\n", preset.c_str(), seconds * 1e3, sympy,
                    sympy / seconds);
  }

 private:
  std::map<std::string, double> seconds_;
};

}  // namespace
}  // namespace kinelab

int main(int argc, char** argv) {
  for (const char* preset : kinelab::kPresets)
    benchmark::RegisterBenchmark((std::string("BM_DerivePoseAndJacobian/") + preset).c_str(),
                                 kinelab::BM_DerivePoseAndJacobian, preset)
        ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  kinelab::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
