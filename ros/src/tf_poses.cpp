#include "lvdot_ros/tf_poses.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "lvdot_ros/msgs.hpp"

namespace lvdot::ros1 {

namespace {

// Every frame the tree names, for the error when the chain is not there.
std::string framesOf(const StaticTransforms& tree) {
  std::set<std::string> names;
  for (const auto& [child, edge] : tree.edges()) {
    names.insert(child);
    names.insert(edge.first);
  }
  std::ostringstream out;
  for (const std::string& n : names) out << (out.tellp() > 0 ? ", " : "") << n;
  return names.empty() ? "no frames" : "frames " + out.str();
}

}  // namespace

TfChain findChain(const std::string& world, const std::string& body, const StaticTransforms& fixed,
                  const std::vector<FrameTransform>& seen) {
  StaticTransforms tree = fixed;                       // the shape: /tf_static and /tf links alike
  std::map<std::string, std::pair<Pose, bool>> first;  // per /tf child: first pose, constant
  for (const FrameTransform& t : seen) {
    tree.add(t.parent, t.child, t.pose);
    const auto [it, added] = first.emplace(t.child, std::pair(t.pose, true));
    if (!added && !it->second.first.isApprox(t.pose, 1e-9)) it->second.second = false;
  }
  std::vector<std::string> path = tree.pathToRoot(body);
  if (!world.empty()) {
    const auto at = std::find(path.begin(), path.end(), world);
    if (at == path.end())
      throw ConversionError("no tf chain from '" + world + "' to the body frame '" + body +
                            "' (the tree has " + framesOf(tree) + ")");
    path.erase(at + 1, path.end());
  }
  if (path.size() < 2)
    throw ConversionError("no tf transform above the body frame '" + body + "' (the tree has " +
                          framesOf(tree) + ")");
  TfChain chain{path, {}};
  bool moves = false;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const auto it = first.find(path[i]);
    const bool on_tf = it != first.end();
    const bool still = !on_tf || it->second.second;
    chain.fixed.push_back(
        still ? std::optional<Pose>(on_tf ? it->second.first : *tree.edge(path[i])) : std::nullopt);
    moves = moves || !still;
  }
  if (!moves)
    throw ConversionError("the tf chain " + path.back() + " -> " + body +
                          " never moves in the first /tf messages: no body motion to follow");
  return chain;
}

TfPoses::TfPoses(TfChain chain, double max_gap) : chain_(std::move(chain)), max_gap_(max_gap) {
  for (std::size_t i = chain_.fixed.size(); i-- > 0;)
    if (!chain_.fixed[i]) {
      links_.emplace(i, PoseBuffer(5.0));
      trigger_ = i;
    }
}

std::optional<Pose> TfPoses::compose(double stamp) {
  Pose world_from_body = Pose::Identity();
  for (std::size_t i = chain_.fixed.size(); i-- > 0;) {
    std::optional<Pose> link = chain_.fixed[i];
    if (!link) link = links_.at(i).at(stamp, max_gap_);
    if (!link) {
      ++gaps_;
      if (first_gap_.empty()) {
        std::ostringstream out;
        out.precision(17);
        out << "no transform " << chain_.frames[i + 1] << " -> " << chain_.frames[i] << " within "
            << max_gap_ << " s of " << stamp << " s";
        first_gap_ = out.str();
      }
      return std::nullopt;
    }
    world_from_body = world_from_body * *link;
  }
  return world_from_body;
}

std::vector<OdometryMsg> TfPoses::add(const std::vector<FrameTransform>& transforms) {
  std::vector<OdometryMsg> out;
  for (const FrameTransform& t : transforms) {
    for (auto& [i, buffer] : links_)
      if (t.child == chain_.frames[i] && t.parent == chain_.frames[i + 1])
        buffer.add(t.stamp, t.pose);  // an out-of-order sample is ignored
  }
  for (const FrameTransform& t : transforms)
    if (t.child == chain_.frames[trigger_] && t.parent == chain_.frames[trigger_ + 1])
      if (const auto pose = compose(t.stamp)) out.push_back({t.stamp, *pose});
  return out;
}

}  // namespace lvdot::ros1
