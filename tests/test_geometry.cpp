#include <gtest/gtest.h>

#include <cmath>

#include "lvdot/core/assignment.hpp"
#include "lvdot/core/box.hpp"
#include "lvdot/core/camera.hpp"
#include "lvdot/core/pose.hpp"

using namespace lvdot;

TEST(Geometry, IoU3dHandComputed) {
  const Box3 a{{0, 0, 0}, {2, 2, 2}};
  const Box3 b{{1, 0, 0}, {2, 2, 2}};  // overlap 1 x 2 x 2 = 4, union 8 + 8 - 4 = 12
  EXPECT_NEAR(iou(a, b), 4.0 / 12.0, 1e-12);
  EXPECT_NEAR(iou(a, a), 1.0, 1e-12);
  EXPECT_EQ(iou(a, Box3{{5, 0, 0}, {2, 2, 2}}), 0.0);
  EXPECT_EQ(iou(a, Box3{{2, 0, 0}, {2, 2, 2}}), 0.0);  // touching faces
  EXPECT_EQ(iou(Box3{}, Box3{}), 0.0);                 // degenerate, no NaN
  const Box3 inner{{0, 0, 0}, {1, 1, 1}};
  EXPECT_NEAR(iou(a, inner), 1.0 / 8.0, 1e-12);
}

TEST(Geometry, IoU2dHandComputed) {
  const Box2 a{0, 0, 10, 10};
  const Box2 b{5, 5, 15, 15};  // 25 / (100 + 100 - 25)
  EXPECT_NEAR(iou(a, b), 25.0 / 175.0, 1e-12);
  EXPECT_NEAR(coverage(Box2{0, 0, 5, 5}, a), 1.0, 1e-12);
  EXPECT_NEAR(coverage(b, a), 0.25, 1e-12);
  EXPECT_EQ(iou(a, Box2{20, 20, 30, 30}), 0.0);
  EXPECT_EQ(iou(Box2{3, 3, 3, 9}, a), 0.0);
}

TEST(Geometry, EnclosingBox) {
  const Box3 e = enclosing(Box3{{0, 0, 0}, {2, 2, 2}}, Box3{{3, 0, 1}, {2, 1, 2}});
  EXPECT_TRUE(e.min().isApprox(Eigen::Vector3d(-1, -1, -1)));
  EXPECT_TRUE(e.max().isApprox(Eigen::Vector3d(4, 1, 2)));
  const Box2 e2 = enclosing(Box2{0, 0, 1, 1}, Box2{2, -1, 3, 0.5});
  EXPECT_DOUBLE_EQ(e2.x1, 0);
  EXPECT_DOUBLE_EQ(e2.y1, -1);
  EXPECT_DOUBLE_EQ(e2.x2, 3);
  EXPECT_DOUBLE_EQ(e2.y2, 1);
}

TEST(Geometry, CameraProjectsAndBackProjects) {
  const PinholeCamera cam{400, 400, 320, 240, 640, 480};
  const auto px = cam.project(Eigen::Vector3d(1, 0.5, 4));
  ASSERT_TRUE(px);
  EXPECT_NEAR(px->x(), 320 + 100, 1e-9);
  EXPECT_NEAR(px->y(), 240 + 50, 1e-9);
  EXPECT_TRUE(cam.backProject(420, 290, 4).isApprox(Eigen::Vector3d(1, 0.5, 4)));
  EXPECT_FALSE(cam.project(Eigen::Vector3d(0, 0, -1)));
}

TEST(Geometry, CameraProjectsBoxFromBodyMount) {
  const PinholeCamera cam{400, 400, 320, 240, 640, 480};
  // Camera at the world origin looking along +x (optical frame from bodyToOpticalRotation).
  Pose world_from_cam = Pose::Identity();
  world_from_cam.linear() = bodyToOpticalRotation();
  const Box3 box{{4, 0, 0}, {1, 1, 1}};  // 1 m cube 4 m ahead, centred on the axis
  const auto b = cam.projectBox(box, world_from_cam.inverse());
  ASSERT_TRUE(b);
  // Nearest face at x = 3.5 spans ±0.5 m: ±400·0.5/3.5 px around the centre.
  EXPECT_NEAR(b->x1, 320 - 400 * 0.5 / 3.5, 1e-6);
  EXPECT_NEAR(b->x2, 320 + 400 * 0.5 / 3.5, 1e-6);
  EXPECT_NEAR(b->y1, 240 - 400 * 0.5 / 3.5, 1e-6);
  const Box3 behind{{-4, 0, 0}, {1, 1, 1}};
  EXPECT_FALSE(cam.projectBox(behind, world_from_cam.inverse()));
}

TEST(Geometry, PoseBufferInterpolatesAndRefusesGaps) {
  PoseBuffer buf;
  EXPECT_TRUE(buf.add(10.0, makePose(0, 0, 0, 0)));
  EXPECT_TRUE(buf.add(10.1, makePose(1, 0, 0, M_PI / 2)));
  EXPECT_FALSE(buf.add(10.05, makePose(0, 0, 0, 0)));  // out of order
  const auto mid = buf.at(10.05, 0.1);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->translation().x(), 0.5, 1e-9);
  EXPECT_NEAR(Eigen::AngleAxisd(mid->rotation()).angle(), M_PI / 4, 1e-9);
  EXPECT_TRUE(buf.at(10.15, 0.1));   // just past the newest: nearest pose
  EXPECT_FALSE(buf.at(10.25, 0.1));  // too far past
  EXPECT_FALSE(buf.at(9.8, 0.1));
  EXPECT_TRUE(buf.add(11.0, makePose(2, 0, 0, 0)));
  EXPECT_FALSE(buf.at(10.5, 0.1));  // between two poses 0.9 s apart: no answer
}

TEST(Geometry, AssignmentIsOptimalNotGreedy) {
  // Greedy would take (0,0)=1 then (1,1)=10: total 11; optimal is (0,1)+(1,0) = 2 + 3 = 5.
  Eigen::MatrixXd cost(2, 2);
  cost << 1, 2, 3, 10;
  const auto pairs = solveAssignment(cost, 100);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0], std::make_pair(0, 1));
  EXPECT_EQ(pairs[1], std::make_pair(1, 0));
}

TEST(Geometry, OptionalAssignmentLeavesPoorPairsOut) {
  // Row 0 fits column 0 well (0.1); the only other pairs are poor (0.9 each). The most pairs
  // are (0,1) + (1,0) = 1.8; with 1.0 for a row and a column left out, (0,0) alone and one
  // row and column out cost 0.1 + 1.0 = 1.1 and win.
  Eigen::MatrixXd cost(2, 2);
  cost << 0.1, 0.9, 0.9, 100;
  EXPECT_EQ(solveAssignment(cost, 50).size(), 2u);
  const auto optional = solveAssignmentOptional(cost, 50, 1.0);
  ASSERT_EQ(optional.size(), 1u);
  EXPECT_EQ(optional[0], std::make_pair(0, 0));
  // Left out costing more than the two poor pairs' excess, the two pairs come back.
  EXPECT_EQ(solveAssignmentOptional(cost, 50, 2.0).size(), 2u);
  // A pair costing the unmatched cost or more is never taken; forbidden and NaN neither.
  Eigen::MatrixXd single(1, 3);
  single << 1.5, 60, std::nan("");
  EXPECT_TRUE(solveAssignmentOptional(single, 50, 1.5).empty());
  const auto one = solveAssignmentOptional(single.transpose(), 50, 1.6);  // rows > columns
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0], std::make_pair(0, 0));
  EXPECT_TRUE(solveAssignmentOptional(Eigen::MatrixXd(3, 0), 50, 1.0).empty());
}

TEST(Geometry, AssignmentRespectsForbiddenAndRectangular) {
  Eigen::MatrixXd cost(3, 2);
  cost << 1, 100, 100, 100, 100, 0.5;
  const auto pairs = solveAssignment(cost, 50);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0], std::make_pair(0, 0));
  EXPECT_EQ(pairs[1], std::make_pair(2, 1));
  EXPECT_TRUE(solveAssignment(Eigen::MatrixXd(0, 3), 1).empty());
  Eigen::MatrixXd nan_cost(1, 1);
  nan_cost << std::nan("");
  EXPECT_TRUE(solveAssignment(nan_cost, 1).empty());
}
