// Reading the same content as bench_bag_read.cpp's ROS1 bag (uncompressed, and with lz4
// or bz2 chunks) from MCAP (ROS 2 CDR messages,
// zstd chunks, as `lvdot sim --format mcap` writes it) and from a rosbag2 .db3, as `lvdot
// run` does. Bytes processed are the ROS1 bag's size for all three, so MB/s compare the
// time to read one content; file_MB gives each file's own size.
#include <benchmark/benchmark.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <filesystem>
#include <string>

#include "lvdot/sim/simulator.hpp"
#include "lvdot_ros/bag_reader.hpp"
#include "lvdot_ros/bag_writer.hpp"

namespace {

// The office scene of bench_bag_read.cpp (seed 1, 4 s) in `name` (its extension: format).
std::string officeScene(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "lvdot_bench_bag_read";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / name).string();
  if (std::filesystem::exists(file)) return file;
  lvdot::sim::SimOptions options;
  options.duration = 4.0;
  lvdot::sim::Simulator simulator("office", 1, lvdot::sim::defaultRig(), options);
  lvdot::ros1::writeSimulationBag(file, simulator);
  return file;
}

// The ROS1 bag again with its chunks compressed (as `rosbag record --lz4` or `-j` write it).
std::string compressedBag(const std::string& name, rosbag::compression::CompressionType type) {
  const std::string plain = officeScene("office_4s_content.bag");
  const std::string file = (std::filesystem::path(plain).parent_path() / name).string();
  if (std::filesystem::exists(file)) return file;
  rosbag::Bag in(plain, rosbag::bagmode::Read);
  rosbag::Bag out(file, rosbag::bagmode::Write);
  out.setCompression(type);
  for (const rosbag::MessageInstance& m : rosbag::View(in))
    out.write(m.getTopic(), m.getTime(), m, m.getConnectionHeader());
  out.close();
  return file;
}

void read(benchmark::State& state, const std::string& name) {
  const std::string path =
      name == "office_4s_lz4.bag"   ? compressedBag(name, rosbag::compression::LZ4)
      : name == "office_4s_bz2.bag" ? compressedBag(name, rosbag::compression::BZ2)
                                    : officeScene(name);
  const auto content =
      static_cast<std::int64_t>(std::filesystem::file_size(officeScene("office_4s_content.bag")));
  long messages = 0;
  for (auto _ : state) {
    lvdot::ros1::BagReader reader(path);
    while (auto m = reader.next()) {
      benchmark::DoNotOptimize(*m);
      ++messages;
    }
  }
  state.SetBytesProcessed(state.iterations() * content);
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  state.counters["messages"] =
      benchmark::Counter(static_cast<double>(messages), benchmark::Counter::kAvgIterations);
}

void BM_ReadSameContentBag(benchmark::State& state) {
  read(state, "office_4s_content.bag");
}
void BM_ReadSameContentBagLz4(benchmark::State& state) {
  read(state, "office_4s_lz4.bag");
}
void BM_ReadSameContentBagBz2(benchmark::State& state) {
  read(state, "office_4s_bz2.bag");
}
void BM_ReadSameContentMcapZstd(benchmark::State& state) {
  read(state, "office_4s.mcap");
}
void BM_ReadSameContentDb3(benchmark::State& state) {
  read(state, "office_4s.db3");
}
BENCHMARK(BM_ReadSameContentBag)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ReadSameContentBagLz4)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ReadSameContentBagBz2)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ReadSameContentMcapZstd)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ReadSameContentDb3)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
