// When a frame is complete, and what goes into it (synchronizer.cpp takes the messages).
#include <algorithm>
#include <cmath>

#include "lvdot/pipeline/synchronizer.hpp"

namespace lvdot {

namespace {
constexpr std::size_t kMaxQueued = 48;  // per camera stream: over a second at 30 Hz
}  // namespace

// Is stream `s` done for a frame at `t`: passed (or not to be waited for), timed out, or
// still awaited? `nearest`: the frame wants its message nearest t; else none before t.
Synchronizer::Wait Synchronizer::waitFor(const Stream& s, double t, bool nearest) const {
  const bool starting = clock_ - first_stamp_ < config_.silent_after;
  if (!s.needed || s.silent || (!s.watermark.started() && !starting)) return Wait::kPassed;
  if (nearest ? s.watermark.nearestKnown(t) : s.watermark.covers(t)) return Wait::kPassed;
  return clock_ >= t + config_.max_wait ? Wait::kTimedOut : Wait::kWaiting;
}

Synchronizer::Wait Synchronizer::waitForPose(double t) const {
  if (static_pose_ || odometry_silent_ || odometry_.newest() >= t) return Wait::kPassed;
  if (!odometry_.started() && clock_ - first_stamp_ >= config_.silent_after) return Wait::kPassed;
  return clock_ >= t + config_.max_pose_wait ? Wait::kTimedOut : Wait::kWaiting;
}

// The camera streams a tick takes a message of: each camera's depth (but the tick's own),
// its 2D boxes, and its color image while it has no boxes.
std::vector<Synchronizer::Stream*> Synchronizer::membersOf() {
  std::vector<Stream*> members;
  for (int c = 0; c < cameras_; ++c) {
    Stream* depth = &streams_[static_cast<std::size_t>(1 + 3 * c)];
    Stream* color = depth + 1;
    Stream* boxes = depth + 2;
    if (depth != &tickStream()) members.push_back(depth);
    members.push_back(boxes);
    if (!boxes->watermark.started()) members.push_back(color);
  }
  return members;
}

double Synchronizer::gapOf(const Stream& s) const {
  return s.kind == Kind::kDepth ? config_.max_visual_gap : config_.boxes_lifetime;
}

const Synchronizer::Queued* Synchronizer::nearest(Stream& s, double t) const {
  const Queued* best = nullptr;
  for (const Queued& q : s.queue) {
    const double d = std::abs(q.stamp - t);
    if (d <= gapOf(s) && (!best || d < std::abs(best->stamp - t))) best = &q;
  }
  return best;
}

// The newest stamp the tick needs a pose at: its scan's last point (deskewing) and the
// camera messages it would take.
double Synchronizer::poseNeeded(const Queued& tick) {
  double need = tick.stamp;
  const auto* scan = std::get_if<LidarScan>(&tick.message);
  if (deskew_ && scan)
    for (const double t : scan->times)
      if (std::isfinite(t)) need = std::max(need, t);
  for (Stream* s : membersOf())
    if (const Queued* q = nearest(*s, tick.stamp)) need = std::max(need, q->stamp);
  return need;
}

bool Synchronizer::tickReady(const Queued& tick) {
  for (const Stream* s : membersOf())
    if (waitFor(*s, tick.stamp, true) == Wait::kWaiting) return false;
  return waitForPose(poseNeeded(tick)) != Wait::kWaiting;
}

void Synchronizer::release(bool all, std::vector<SyncFrame>& out) {
  Stream& ticks = tickStream();
  Stream* primary = mode_ == Mode::kFused && cameras_ > 0 ? &streams_[1] : nullptr;
  while (true) {
    const Queued* tick = ticks.queue.empty() ? nullptr : &ticks.queue.front();
    const Queued* carry = nullptr;  // the next primary depth stamp owed an output frame
    if (primary)
      for (const Queued& q : primary->queue)
        if (q.stamp > released_) {
          carry = &q;
          break;
        }
    if (!tick && !carry) break;
    if (carry && (!tick || carry->stamp < tick->stamp)) {
      // A carry goes out once no scan stamped before it is still to come.
      const Wait wait = waitFor(streams_[0], carry->stamp, false);
      if (!all && wait == Wait::kWaiting) break;
      if (wait == Wait::kTimedOut) ++counters_.lidar.waited_out;
      SyncFrame frame;
      frame.kind = SyncFrame::Kind::kCarry;
      frame.stamp = released_ = carry->stamp;
      ++counters_.carries;
      out.push_back(std::move(frame));
      continue;
    }
    if (!all && !tickReady(*tick)) break;
    Queued q = std::move(ticks.queue.front());
    ticks.queue.pop_front();
    emitTick(std::move(q), out);
  }
  trim();
}

template <class Message>
bool Synchronizer::attach(Stream& s, double t, std::vector<Posed<Message>>& into) {
  Queued* q = const_cast<Queued*>(nearest(s, t));
  if (!q) return false;
  const auto pose = poses_.at(q->stamp, config_.max_pose_gap);
  if (!pose) {
    if (!q->no_pose) ++countersOf(s.kind).no_pose;
    q->no_pose = true;
    return false;
  }
  q->used = true;
  into.push_back(Posed<Message>{std::get<Message>(q->message), *pose});
  return true;
}

void Synchronizer::emitTick(Queued tick, std::vector<SyncFrame>& out) {
  const double t = tick.stamp;
  released_ = t;
  // Timed-out waits are counted once, on the frame that went without.
  for (const Stream* s : membersOf())
    if (waitFor(*s, t, true) == Wait::kTimedOut) ++countersOf(s->kind).waited_out;
  if (waitForPose(poseNeeded(tick)) == Wait::kTimedOut) ++counters_.odometry.waited_out;
  Stream& ticks = tickStream();
  const auto pose = poses_.at(t, config_.max_pose_gap);
  if (!pose) {
    ++countersOf(ticks.kind).no_pose;
    return;
  }
  SyncFrame frame;
  frame.stamp = t;
  frame.world_from_body = *pose;
  if (auto* scan = std::get_if<LidarScan>(&tick.message)) {
    if (deskew_ && !scan->times.empty()) {
      double lo = t, hi = t;
      for (const double time : scan->times)
        if (std::isfinite(time)) lo = std::min(lo, time), hi = std::max(hi, time);
      frame.sweep_poses = poses_.between(lo, hi);
    }
    frame.scan = std::move(*scan);
  } else {
    frame.depth.push_back({std::get<DepthFrame>(std::move(tick.message)), *pose});
  }
  for (Stream* s : membersOf()) {
    if (s->kind == Kind::kDepth) attach(*s, t, frame.depth);
    if (s->kind == Kind::kBoxes) attach(*s, t, frame.boxes);
    if (s->kind == Kind::kColor) attach(*s, t, frame.color);
  }
  ++counters_.ticks;
  out.push_back(std::move(frame));
}

// Camera messages no later tick can take leave; so do the oldest of an overfull queue.
void Synchronizer::trim() {
  for (Stream& s : streams_) {
    if (&s == &tickStream()) continue;
    const auto useless = [&](const Queued& q) {
      return q.stamp < released_ - gapOf(s) || s.queue.size() > kMaxQueued;
    };
    while (!s.queue.empty() && useless(s.queue.front())) {
      if (!s.queue.front().used) ++countersOf(s.kind).unused;
      s.queue.pop_front();
    }
  }
}

}  // namespace lvdot
