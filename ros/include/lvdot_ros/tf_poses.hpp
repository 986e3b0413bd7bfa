#pragma once
// The body pose from /tf when a bag has no odometry topic: the chain of transforms from a
// world frame down to the body frame (map -> odom -> base_link, camera_init -> body …),
// composed at the stamps of its moving link nearest the body.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lvdot/core/messages.hpp"
#include "lvdot/core/pose.hpp"
#include "lvdot_ros/tf_static.hpp"

namespace lvdot::ros1 {

// The chain's frames and which of its links move, fixed before streaming from the first
// /tf and /tf_static messages.
struct TfChain {
  std::vector<std::string> frames;  // body first, world last
  // Per link (frames[i] in frames[i + 1]): its fixed pose, or none when it moves.
  std::vector<std::optional<Pose>> fixed;
  const std::string& world() const { return frames.back(); }
};

// Finds the chain from `body` up to `world` ("" = the root of the tree above `body`).
// `fixed` holds /tf_static; `seen` the first /tf transforms: a link whose samples there
// never change is taken as fixed (static transforms some drivers publish on /tf). Throws
// ConversionError, saying which frames the tree has, when there is no such chain or no
// link of it moves.
TfChain findChain(const std::string& world, const std::string& body, const StaticTransforms& fixed,
                  const std::vector<FrameTransform>& seen);

// Composes body poses while /tf streams, in bag order. Causal: the other moving links are
// interpolated between their samples, or held from the nearest one within `max_gap`.
class TfPoses {
 public:
  TfPoses(TfChain chain, double max_gap);

  // The body poses this message completes: one per transform of the lowest moving link.
  // A pose some other link has no transform for within max_gap is skipped and counted.
  std::vector<OdometryMsg> add(const std::vector<FrameTransform>& transforms);

  const TfChain& chain() const { return chain_; }
  long gaps() const { return gaps_; }
  const std::string& firstGap() const { return first_gap_; }

 private:
  std::optional<Pose> compose(double stamp);

  TfChain chain_;
  double max_gap_;
  std::size_t trigger_ = 0;                  // the lowest moving link
  std::map<std::size_t, PoseBuffer> links_;  // the moving links' recent samples
  long gaps_ = 0;
  std::string first_gap_;
};

}  // namespace lvdot::ros1
