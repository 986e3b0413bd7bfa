// The simulated learned 3D detector: seeded, misses in bursts at a realistic rate,
// clutter with low scores, duplicates, noise growing with range.
#include <gtest/gtest.h>

#include <cmath>

#include "lvdot/sim/box_detector.hpp"

namespace lvdot::sim {
namespace {

TruthFrame people(double stamp, double range) {
  TruthFrame f;
  f.stamp = stamp;
  for (int id = 1; id <= 5; ++id) {
    TruthObject o;
    o.id = id;
    const double a = 0.6 * id;  // on a circle around the sensor, 0.6 rad apart
    o.box = Box3{Eigen::Vector3d(range * std::cos(a), range * std::sin(a), 0.85),
                 Eigen::Vector3d(0.5, 0.5, 1.7)};
    f.objects.push_back(o);
  }
  return f;
}

struct Stats {
  long truth = 0, hits = 0, miss_runs = 0, high_clutter = 0, clutter = 0;
  double error2 = 0.0;
};

Stats run(double range, std::uint64_t seed, int frames = 2000) {
  BoxDetector detector(BoxDetectorOptions{}, seed);
  Stats s;
  std::vector<bool> was_missed(6, false);
  for (int k = 0; k < frames; ++k) {
    const TruthFrame truth = people(0.1 * k, range);
    const DetectionFrame out = detector.detect(truth, Eigen::Vector3d::Zero());
    for (const TruthObject& o : truth.objects) {
      ++s.truth;
      bool found = false;
      for (const Detection& d : out.detections)
        if ((d.box.center - o.box.center).head<2>().norm() < 0.5 && !found) {
          found = true;
          s.error2 += (d.box.center - o.box.center).head<2>().squaredNorm();
        }
      s.hits += found;
      if (!found && !was_missed[o.id]) ++s.miss_runs;
      was_missed[o.id] = !found;
    }
    for (const Detection& d : out.detections) {
      bool near_person = false;
      for (const TruthObject& o : truth.objects)
        near_person = near_person || (d.box.center - o.box.center).head<2>().norm() < 0.6;
      if (near_person) continue;
      ++s.clutter;
      s.high_clutter += d.score >= 0.5;
    }
  }
  return s;
}

TEST(SimBoxDetector, MissesFiveToTwentyPercentInBursts) {
  const Stats s = run(5.0, 1);
  const double miss = 1.0 - static_cast<double>(s.hits) / static_cast<double>(s.truth);
  EXPECT_GT(miss, 0.05);
  EXPECT_LT(miss, 0.20);
  const double mean_run = static_cast<double>(s.truth - s.hits) / static_cast<double>(s.miss_runs);
  EXPECT_GT(mean_run, 1.5) << "misses come in bursts";
  EXPECT_GT(s.clutter, 100);
  EXPECT_LT(s.high_clutter, s.clutter / 20) << "clutter scores low";
}

TEST(SimBoxDetector, CentreNoiseGrowsWithRange) {
  const Stats near = run(2.0, 3, 500), far = run(15.0, 3, 500);
  const double rms_near = std::sqrt(near.error2 / static_cast<double>(near.hits));
  const double rms_far = std::sqrt(far.error2 / static_cast<double>(far.hits));
  EXPECT_GT(rms_far, 1.8 * rms_near) << rms_near << " m at 2 m, " << rms_far << " m at 15 m";
}

TEST(SimBoxDetector, SameSeedSameBoxes) {
  BoxDetector a(BoxDetectorOptions{}, 7), b(BoxDetectorOptions{}, 7), c(BoxDetectorOptions{}, 8);
  bool differs = false;
  for (int k = 0; k < 50; ++k) {
    const DetectionFrame x = a.detect(people(0.1 * k, 4.0), Eigen::Vector3d::Zero());
    const DetectionFrame y = b.detect(people(0.1 * k, 4.0), Eigen::Vector3d::Zero());
    const DetectionFrame z = c.detect(people(0.1 * k, 4.0), Eigen::Vector3d::Zero());
    ASSERT_EQ(x.detections.size(), y.detections.size());
    for (std::size_t i = 0; i < x.detections.size(); ++i) {
      EXPECT_EQ(x.detections[i].box.center, y.detections[i].box.center);
      EXPECT_EQ(x.detections[i].score, y.detections[i].score);
    }
    differs = differs || x.detections.size() != z.detections.size() ||
              (!x.detections.empty() && x.detections[0].box.center != z.detections[0].box.center);
  }
  EXPECT_TRUE(differs);
}

TEST(SimBoxDetector, TruthBoxesAreTheObservableObjects) {
  TruthFrame f = people(1.0, 3.0);
  f.objects[2].observable = false;
  const DetectionFrame out = truthBoxes(f);
  ASSERT_EQ(out.detections.size(), 4u);
  EXPECT_EQ(out.detections[0].box.center, f.objects[0].box.center);
  EXPECT_EQ(out.detections[0].cls, "person");
}

}  // namespace
}  // namespace lvdot::sim
