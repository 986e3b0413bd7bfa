#pragma once
// `lvdot run`'s account of a bag: every message read or skipped with its reason, per topic
// (summary.json and one stderr warning per topic and reason), and the error when a stream
// the mode needs had nothing usable.
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "lvdot/core/messages.hpp"
#include "lvdot/pipeline/pipeline.hpp"
#include "lvdot_ros/bag_reader.hpp"

namespace lvdot::cli {

// The first and last stamp of each kind of message the pipeline was given.
class StreamSpans {
 public:
  void add(const SensorMessage& message);
  // "[a, b] s" of a kind (the variant index of SensorMessage), or "none".
  std::string describe(std::size_t kind) const;

 private:
  struct Span {
    double first = 0.0, last = 0.0;
    long count = 0;
  };
  Span spans_[std::variant_size_v<SensorMessage>];
};

// Per topic of the bag: its messages, read, and skipped by reason (summary.json).
nlohmann::json topicsJson(const ros1::BagReader& reader);

// One warning per topic and reason with the count and the first error; then the
// pipeline's own skips (no pose, out of order, no color detector).
void warnSkipped(const ros1::BagReader& reader, const PipelineCounters& counters,
                 std::ostream& err);
// One warning per kind of stream for messages the Synchronizer dropped for their stamps
// (late, far from the clock); camera frames no tick used are normal and not warned of.
void warnSync(const SyncCounters& counters, std::ostream& err);

// The error when a stream the mode needs gave nothing usable: every message of it skipped
// (naming the topic and the first reason), or no message with a body pose (odometry on
// another clock than the sensors: suggests --static). None when the run had what it needs.
std::optional<std::string> missingStream(const ros1::BagReader& reader, Mode mode,
                                         const PipelineCounters& counters,
                                         const StreamSpans& spans);

}  // namespace lvdot::cli
