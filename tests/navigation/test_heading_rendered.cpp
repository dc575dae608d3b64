// The desired heading of eq. 1-2 from rendered panoramas (issue 14, tests,
// "Heading"): two nodes' reference views rendered in the simulated office at
// known poses, query panoramas rendered at known poses between them. The
// truth of the weighted rule is the circular mean of the TRUE relative
// orientations (node yaw - robot yaw) with the measured similarities as
// weights; evermap's estimate must be within 1 degree of it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "evermap/core/angles.h"
#include "evermap/navigation/node_measurement.h"
#include "evermap/navigation/visual_heading.h"
#include "rendered_views.h"

namespace evermap::navigation {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

class RenderedHeading : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { office_ = new testing::RenderedOffice(); }
  static void TearDownTestSuite() {
    delete office_;
    office_ = nullptr;
  }
  static vision::SphericalView ViewAt(double x, double y, double yaw) { return office_->ViewAt(x, y, yaw); }
  static NodeMeasurement Measure(const vision::SphericalView& node, const vision::SphericalView& query) {
    return MeasureNode(0, node, query, vision::MatchOptions{}, vision::RelativePoseOptions{}, 1);
  }

  static testing::RenderedOffice* office_;
};

testing::RenderedOffice* RenderedHeading::office_ = nullptr;

// The south leg of the route: node k at (7.0, 4.5) facing east (0 deg),
// node j 2 m further at (9.0, 4.5) facing 10 deg (a gentle bend).
constexpr double kKx = 7.0, kJx = 9.0, kY = 4.5, kKYaw = 0.0, kJYaw = 10 * kDeg;

TEST_F(RenderedHeading, WeightedRuleWithinOneDegreeOfTruth) {
  const vision::SphericalView k = ViewAt(kKx, kY, kKYaw);
  const vision::SphericalView j = ViewAt(kJx, kY, kJYaw);
  int checked = 0;
  for (const double along : {0.3, 0.8, 1.3, 1.7}) {
    for (const double yaw_deg : {-20.0, -5.0, 12.0, 25.0}) {
      const double yaw = yaw_deg * kDeg;
      const vision::SphericalView q = ViewAt(kKx + along, kY + 0.05, yaw);
      const NodeMeasurement mk = Measure(k, q), mj = Measure(j, q);
      ASSERT_TRUE(mk.theta_rad && mj.theta_rad) << "along " << along << " yaw " << yaw_deg;
      // Each node's own angle is right...
      EXPECT_NEAR(*mk.theta_rad, WrapToPi(kKYaw - yaw), 1.0 * kDeg);
      EXPECT_NEAR(*mj.theta_rad, WrapToPi(kJYaw - yaw), 1.0 * kDeg);
      const auto estimate = CombineHeadings(NodeHeading{*mk.theta_rad, double(mk.similarity)},
                                            NodeHeading{*mj.theta_rad, double(mj.similarity)});
      const auto truth = CombineHeadings(NodeHeading{WrapToPi(kKYaw - yaw), double(mk.similarity)},
                                         NodeHeading{WrapToPi(kJYaw - yaw), double(mj.similarity)});
      ASSERT_TRUE(estimate && truth);
      EXPECT_NEAR(WrapToPi(estimate->theta_rad - truth->theta_rad), 0.0, 1.0 * kDeg)
          << "along " << along << " yaw " << yaw_deg;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 16);
}

TEST_F(RenderedHeading, WeightsFollowTheSimilarities) {
  // Walking from k to j, k's similarity falls, j's rises, and so does w_j.
  const vision::SphericalView k = ViewAt(kKx, kY, kKYaw);
  const vision::SphericalView j = ViewAt(kJx, kY, kJYaw);
  std::vector<double> wj;
  for (const double along : {0.1, 1.0, 1.9}) {
    const vision::SphericalView q = ViewAt(kKx + along, kY, 0.0);
    const NodeMeasurement mk = Measure(k, q), mj = Measure(j, q);
    const auto h = CombineHeadings(NodeHeading{*mk.theta_rad, double(mk.similarity)},
                                   NodeHeading{*mj.theta_rad, double(mj.similarity)});
    ASSERT_TRUE(h);
    EXPECT_DOUBLE_EQ(h->weight_next, double(mj.similarity) / (mk.similarity + mj.similarity));
    wj.push_back(h->weight_next);
  }
  EXPECT_LT(wj[0], 0.5);
  EXPECT_LT(wj[0], wj[1]);
  EXPECT_LT(wj[1], wj[2]);
  EXPECT_GT(wj[2], 0.5);
}

TEST_F(RenderedHeading, WrapAroundOneEightyIsSafe) {
  // The robot faces backwards: node k (0 deg) is at +179 deg relative to it,
  // node j (2 deg) at -179 deg. A plain weighted sum would say ~0 (go on);
  // the circular mean says turn round, +-180.
  const double yaw = WrapToPi(std::numbers::pi + 1.0 * kDeg);
  const vision::SphericalView k = ViewAt(kKx, kY, 0.0);
  const vision::SphericalView j = ViewAt(kKx + 0.6, kY, 2.0 * kDeg);
  const vision::SphericalView q = ViewAt(kKx + 0.3, kY, yaw);
  const NodeMeasurement mk = Measure(k, q), mj = Measure(j, q);
  ASSERT_TRUE(mk.theta_rad && mj.theta_rad);
  EXPECT_NEAR(std::abs(*mk.theta_rad), 179 * kDeg, 1.0 * kDeg);
  EXPECT_NEAR(std::abs(*mj.theta_rad), 179 * kDeg, 1.0 * kDeg);
  EXPECT_LT(*mk.theta_rad * *mj.theta_rad, 0.0) << "the two votes straddle +-180";
  const auto h = CombineHeadings(NodeHeading{*mk.theta_rad, double(mk.similarity)},
                                 NodeHeading{*mj.theta_rad, double(mj.similarity)});
  ASSERT_TRUE(h);
  EXPECT_GT(std::abs(h->theta_rad), 177 * kDeg);
}

TEST_F(RenderedHeading, TranslationPointsAtTheNodeCentre) {
  // The robot 0.4 m left of the line, 1.5 m before node j, facing along it:
  // j's centre is ahead and to the right, atan2(-0.4, 1.5) = -14.9 deg.
  const vision::SphericalView j = ViewAt(kJx, kY, 0.0);
  const vision::SphericalView q = ViewAt(kJx - 1.5, kY + 0.4, 0.0);
  const NodeMeasurement m = Measure(j, q);
  ASSERT_TRUE(m.to_centre_rad && m.passed);
  EXPECT_NEAR(*m.to_centre_rad, std::atan2(-0.4, 1.5), 3.0 * kDeg);
  EXPECT_FALSE(*m.passed);
  // ... and once past it, the robot is ahead of the node.
  const NodeMeasurement past = Measure(j, ViewAt(kJx + 0.8, kY + 0.1, 0.0));
  ASSERT_TRUE(past.passed);
  EXPECT_TRUE(*past.passed);
}

}  // namespace
}  // namespace evermap::navigation
