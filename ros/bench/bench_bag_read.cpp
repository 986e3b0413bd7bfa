// Reading a bag as `lvdot run` does: records, chunks, the merge by receive time and the
// conversion to lvdot messages (scans, depth frames, poses). The bag is the office scene of
// `lvdot sim` (30 Hz depth, 10 Hz scans, 100 Hz odometry), written once per process, or the
// bag named by LVDOT_BENCH_BAG (to measure one's own recordings).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "lvdot/core/memory.hpp"
#include "lvdot/sim/simulator.hpp"
#include "lvdot_ros/bag_reader.hpp"
#include "lvdot_ros/bag_writer.hpp"

namespace {

const std::string& officeBag() {
  static const std::string path = []() -> std::string {
    if (const char* own = std::getenv("LVDOT_BENCH_BAG")) return own;
    const auto dir = std::filesystem::temp_directory_path() / "lvdot_bench_bag_read";
    std::filesystem::create_directories(dir);
    const std::string file = (dir / "office_4s.bag").string();
    lvdot::sim::SimOptions options;
    options.duration = 4.0;
    lvdot::sim::Simulator simulator("office", 1, lvdot::sim::defaultRig(), options);
    lvdot::ros1::writeSimulationBag(file, simulator);
    return file;
  }();
  return path;
}

void BM_ReadBag(benchmark::State& state) {
  const std::string& path = officeBag();
  const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
  long messages = 0;
  for (auto _ : state) {
    lvdot::ros1::BagReader reader(path);
    while (auto m = reader.next()) {
      benchmark::DoNotOptimize(*m);
      ++messages;
    }
  }
  state.SetBytesProcessed(state.iterations() * bytes);
  state.counters["messages"] =
      benchmark::Counter(static_cast<double>(messages), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ReadBag)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Opening alone: the index, the rig (camera_info, /tf_static) and the topic plan.
void BM_OpenBag(benchmark::State& state) {
  const std::string& path = officeBag();
  for (auto _ : state) {
    lvdot::ros1::BagReader reader(path);
    benchmark::DoNotOptimize(reader);
  }
}
BENCHMARK(BM_OpenBag)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

int main(int argc, char** argv) {
  lvdot::keepFreedMemory();  // as the lvdot executables
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::filesystem::remove_all(std::filesystem::temp_directory_path() / "lvdot_bench_bag_read");
  return 0;
}
