#include "lvdot/pipeline/synchronizer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lvdot {

namespace {
// Far stamps in a row that start a new clock (every stream jumped: a restarted recording
// or a looped bag) rather than being one stream's wrong stamps.
constexpr std::size_t kEpochConfirm = 8;
std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", s);
  return text;
}
}  // namespace

Synchronizer::Synchronizer(const PipelineConfig& config, Mode mode, int cameras, bool deskew,
                           bool color_detector)
    : config_(config),
      mode_(mode),
      cameras_(cameras),
      deskew_(deskew),
      static_pose_(config.pose_source == "static"),
      poses_(static_pose_ ? PoseBuffer::fixedAt(Pose(config.static_pose)) : PoseBuffer(5.0)) {
  Stream lidar;
  lidar.kind = Kind::kLidar;
  lidar.needed = mode != Mode::kCamera;
  streams_.push_back(lidar);
  for (int c = 0; c < cameras; ++c) {
    for (const Kind kind : {Kind::kDepth, Kind::kColor, Kind::kBoxes}) {
      Stream s;
      s.kind = kind;
      s.camera = c;
      s.needed = mode != Mode::kLidar && (kind != Kind::kColor || color_detector);
      streams_.push_back(s);
    }
  }
}

std::string Synchronizer::nameOf(const Stream& s) const {
  const std::string camera = " of camera " + std::to_string(s.camera);
  switch (s.kind) {
    case Kind::kDepth:
      return "depth" + camera;
    case Kind::kColor:
      return "color" + camera;
    case Kind::kBoxes:
      return "2D boxes" + camera;
    default:
      return "LiDAR";
  }
}

StreamCounters& Synchronizer::countersOf(Kind kind) {
  switch (kind) {
    case Kind::kOdometry:
      return counters_.odometry;
    case Kind::kDepth:
      return counters_.depth;
    case Kind::kColor:
      return counters_.color;
    case Kind::kBoxes:
      return counters_.boxes;
    default:
      return counters_.lidar;
  }
}

// The index in streams_ of a message's stream; -1 for odometry and unknown cameras.
int Synchronizer::streamIndex(const SensorMessage& message) const {
  int camera = 0, offset = 0;
  if (const auto* d = std::get_if<DepthFrame>(&message)) camera = d->camera, offset = 1;
  if (const auto* i = std::get_if<ColorImage>(&message)) camera = i->camera, offset = 2;
  if (const auto* b = std::get_if<Detections2D>(&message)) camera = b->camera, offset = 3;
  if (std::holds_alternative<OdometryMsg>(message)) return -1;
  if (offset == 0) return 0;
  if (camera < 0 || camera >= cameras_) return -1;
  return 3 * camera + offset;
}

Synchronizer::Stream* Synchronizer::streamOf(const SensorMessage& message) {
  const int i = streamIndex(message);
  return i < 0 ? nullptr : &streams_[static_cast<std::size_t>(i)];
}

Synchronizer::Stream& Synchronizer::tickStream() {
  return streams_[mode_ == Mode::kCamera && cameras_ > 0 ? 1 : 0];
}

std::vector<std::string> Synchronizer::takeNotes() {
  std::vector<std::string> notes;
  notes.swap(notes_);
  return notes;
}

std::size_t Synchronizer::queued() const {
  std::size_t n = far_.size();
  for (const Stream& s : streams_) n += s.queue.size();
  return n;
}

std::vector<SyncFrame> Synchronizer::push(const SensorMessage& message) {
  std::vector<SyncFrame> out;
  const double stamp = stampOf(message);
  Stream* stream = streamOf(message);
  const bool odometry = std::holds_alternative<OdometryMsg>(message);
  if (!odometry && (!stream || !stream->needed)) {  // the mode does not use it
    if (stream) ++countersOf(stream->kind).received;
    return out;
  }
  StreamCounters& counts = countersOf(odometry ? Kind::kOdometry : stream->kind);
  ++counts.received;
  if (!std::isfinite(stamp)) {
    ++counts.far_stamp;
    notes_.push_back((odometry ? std::string("odometry") : nameOf(*stream)) +
                     " message with a stamp that is not a number: skipped");
    return out;
  }
  // Odometry keeps no clock of its own (it may be on another one: its poses then fit no
  // sensor stamp, which the run reports); it waits with far sensor messages it belongs to.
  const auto far_from = [&](double t) { return std::abs(stamp - t) > config_.max_stamp_jump; };
  if (odometry) {
    if (!far_.empty() && !far_from(stampOf(far_.front())))
      far_.push_back(message);
    else
      accept(message, out);
    return out;
  }
  if (clock_set_ && far_from(clock_)) {
    if (!far_.empty() && far_from(stampOf(far_.front()))) dropFar();
    far_.push_back(message);
    if (newClock()) startEpoch(out);
    return out;
  }
  if (!far_.empty()) dropFar();  // the input is still on its clock: those stamps were wrong
  accept(message, out);
  return out;
}

// The far messages show a new clock once enough of them came in a row, from two streams
// or more (one stream's wrong stamps are not a new clock) unless only one stream speaks.
bool Synchronizer::newClock() const {
  std::vector<int> from;
  std::size_t sensor = 0, active = 0;
  for (const SensorMessage& m : far_) {
    const int i = streamIndex(m);
    if (i < 0) continue;  // odometry
    ++sensor;
    if (std::find(from.begin(), from.end(), i) == from.end()) from.push_back(i);
  }
  for (const Stream& s : streams_) active += s.needed && s.watermark.started();
  return sensor >= kEpochConfirm && from.size() >= std::clamp<std::size_t>(active, 1, 2);
}

std::vector<SyncFrame> Synchronizer::flush() {
  std::vector<SyncFrame> out;
  dropFar();
  release(true, out);
  for (Stream& s : streams_) {
    for (const Queued& q : s.queue)
      if (!q.used) ++countersOf(s.kind).unused;
    s.queue.clear();
  }
  return out;
}

void Synchronizer::dropFar() {
  if (far_.empty()) return;
  for (const SensorMessage& m : far_) {
    Stream* s = streamOf(m);
    ++countersOf(s ? s->kind : Kind::kOdometry).far_stamp;
  }
  notes_.push_back(std::to_string(far_.size()) + " message(s) stamped near " +
                   seconds(stampOf(far_.front())) + ", more than pipeline.max_stamp_jump (" +
                   seconds(config_.max_stamp_jump) + " s) from the input's clock " +
                   seconds(clock_) + ": skipped");
  far_.clear();
}

// Every stream's stamps moved together: what the old clock held goes out, and the new
// clock starts afresh from the messages that showed it.
void Synchronizer::startEpoch(std::vector<SyncFrame>& out) {
  const std::vector<SensorMessage> held = std::move(far_);
  far_.clear();
  const double old_clock = clock_;
  for (SyncFrame& f : flush()) out.push_back(std::move(f));
  for (Stream& s : streams_) {
    s.watermark = StreamWatermark();
    s.silent = false;
  }
  odometry_silent_ = false;
  if (!static_pose_ && stampOf(held.front()) < old_clock) {  // back in time: poses anew
    odometry_ = StreamWatermark();
    poses_ = PoseBuffer(5.0);
  }
  clock_set_ = false;
  released_ = -1e300;
  ++counters_.epochs;
  notes_.push_back("every stream's stamps jumped from " + seconds(old_clock) + " to " +
                   seconds(stampOf(held.front())) + ": a new clock from there");
  for (const SensorMessage& m : held) accept(m, out);
}

void Synchronizer::accept(const SensorMessage& message, std::vector<SyncFrame>& out) {
  const double stamp = stampOf(message);
  if (const auto* odom = std::get_if<OdometryMsg>(&message)) {
    if (poses_.add(stamp, odom->pose) && odometry_.advance(stamp)) {
      if (odometry_silent_) notes_.push_back("odometry again from " + seconds(stamp));
      odometry_silent_ = false;
    } else {
      ++counters_.odometry.out_of_order;
    }
  } else {
    if (!clock_set_) first_stamp_ = clock_ = stamp, clock_set_ = true;
    clock_ = std::max(clock_, stamp);
    Stream& s = *streamOf(message);
    StreamCounters& counts = countersOf(s.kind);
    const bool tick = &s == &tickStream();
    const double gap = s.kind == Kind::kDepth ? config_.max_visual_gap : config_.boxes_lifetime;
    if (!s.watermark.advance(stamp)) {
      ++counts.out_of_order;
    } else if (tick ? stamp <= released_ : stamp < released_ - gap) {
      ++counts.late;
    } else {
      if (s.silent) notes_.push_back(nameOf(s) + " again from " + seconds(stamp));
      s.silent = false;
      s.queue.push_back(Queued{message, stamp});
    }
  }
  updateSilence();
  release(false, out);
}

void Synchronizer::updateSilence() {
  const auto quiet = [&](const StreamWatermark& w) {
    return w.started() && clock_ - w.newest() > config_.silent_after;
  };
  for (Stream& s : streams_) {
    if (!s.needed || s.silent || !quiet(s.watermark)) continue;
    s.silent = true;
    ++countersOf(s.kind).silences;
    notes_.push_back("no " + nameOf(s) + " for " + seconds(config_.silent_after) +
                     " s (the last stamped " + seconds(s.watermark.newest()) +
                     "): frames go on without it");
  }
  if (!static_pose_ && !odometry_silent_ && quiet(odometry_)) {
    odometry_silent_ = true;
    ++counters_.odometry.silences;
    notes_.push_back("no odometry for " + seconds(config_.silent_after) + " s (the last " +
                     seconds(odometry_.newest()) + "): messages without a pose are skipped");
  }
}

}  // namespace lvdot
