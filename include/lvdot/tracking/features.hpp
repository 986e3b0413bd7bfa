#pragma once
// The association feature of a detection or a track, f = [pos(3), dim(3), len, std(3)], and
// the weighted cosine similarity used to rank candidate pairs (paper §III-D).
//
// Cosine similarity is blind to a common scale and sensitive to the origin. With raw world
// positions (or positions relative to the robot, as in the reference) a 0.3 m offset of an
// object 8 m away turns the vector by ~2°, and an offset along the line of sight hardly at
// all: every candidate scores ~1. Positions are therefore taken relative to an anchor, the
// track's *predicted* centre: the track's own position part is zero and a detection's is its
// offset from the prediction. Then cos = 1 for a detection exactly at the prediction with the
// same shape, and it falls as the weighted offset grows against the weighted shape part
// (for equal shapes S: cos = 1 / sqrt(1 + |W·Δ|² / |S|²)), in every direction alike.
#include <Eigen/Core>
#include <array>
#include <string>

namespace lvdot {

using Feature = Eigen::Matrix<double, 10, 1>;
using FeatureWeights = std::array<double, 10>;

// What a feature is made of, before weighting.
struct FeatureInput {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // world frame, m
  Eigen::Vector3d size = Eigen::Vector3d::Zero();    // whole-object box, m
  double num_points = 0.0;                           // len
  Eigen::Vector3d spread = Eigen::Vector3d::Zero();  // per-axis std of the points, m
  std::string cls;                                   // another detector's class; "" matches any
};

// Weighted feature with the position expressed relative to `anchor`. Non-finite entries
// become 0 so that a bad input can lower a similarity but never poison it.
Feature makeFeature(const FeatureInput& in, const Eigen::Vector3d& anchor,
                    const FeatureWeights& weights);

// Cosine of the angle between two features, in [-1, 1]; 0 when either is the zero vector.
double cosineSimilarity(const Feature& a, const Feature& b);

}  // namespace lvdot
