// AdaptiveView: the node's features under the STM/LTM memory; ApplyDay as one
// sleep phase, its bookkeeping of rows and identities, and its errors.
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/map/adaptive_view.h"

namespace evermap::map {
namespace {

using memory::FeatureId;
using memory::Store;
using Ids = std::vector<std::optional<FeatureId>>;

const vision::EquirectCamera kCamera = vision::EquirectCamera::SquarePixels(64, 32);

// A view of `n` features whose descriptor bytes all equal `tag + i` (so rows
// can be told apart) at columns 2i.
vision::SphericalView MakeView(int n, uint8_t tag, const vision::EquirectCamera& camera = kCamera,
                               vision::DetectorKind detector = vision::DetectorKind::kOrbUpright) {
  std::vector<vision::ViewKeypoint> keypoints;
  vision::DescriptorMatrix d(vision::DescriptorKind::kBinary, 32);
  for (int i = 0; i < n; ++i) {
    keypoints.push_back({{2.0 * i, 10.0}, 1.0f, 7.0f, 0});
    const std::vector<uint8_t> row(32, static_cast<uint8_t>(tag + i));
    d.AppendBinary(row);
  }
  return vision::SphericalView(camera, detector, std::move(keypoints), std::move(d));
}

uint8_t Tag(const AdaptiveView& a, FeatureId id) {
  for (size_t i = 0; i < a.ids().size(); ++i) {
    if (a.ids()[i] == id) return a.features().descriptors().BinaryRow(i)[0];
  }
  ADD_FAILURE() << "id " << id << " not stored";
  return 0;
}

TEST(AdaptiveView, TeachViewSeedsLongTermMemory) {
  const AdaptiveView a = AdaptiveView::FromTeachView(MakeView(5, 0), {});
  EXPECT_EQ(a.ids(), (std::vector<FeatureId>{0, 1, 2, 3, 4}));
  EXPECT_EQ(a.next_id(), 5u);
  EXPECT_EQ(a.memory().Count(Store::kLongTerm), 5u);
  EXPECT_EQ(a.memory().Count(Store::kShortTerm), 0u);
  EXPECT_TRUE(a.LongTermView() == MakeView(5, 0));
  EXPECT_TRUE(a.StoreView(Store::kShortTerm).empty());
}

TEST(AdaptiveView, ApplyDayRehearsesAddsAndKeepsStoredDescriptors) {
  AdaptiveView a = AdaptiveView::FromTeachView(MakeView(3, 0), {});
  // Day view: rows 0 and 1 are stored features 2 and 0, row 2 is new.
  const vision::SphericalView day = MakeView(3, 100);
  const Ids matched = {FeatureId{2}, FeatureId{0}, std::nullopt};
  const memory::UpdateReport r = a.ApplyDay(day, matched);
  EXPECT_EQ(r.rehearsed, 2u);
  EXPECT_EQ(r.decayed, 1u);  // id 1 missed
  EXPECT_EQ(r.added, 1u);
  EXPECT_EQ(a.ids(), (std::vector<FeatureId>{0, 1, 2, 3}));
  EXPECT_EQ(a.next_id(), 4u);
  // Matched features keep their stored rows; the new one brings the day's.
  EXPECT_EQ(Tag(a, 0), 0);
  EXPECT_EQ(Tag(a, 2), 2);
  EXPECT_EQ(Tag(a, 3), 102);
  std::vector<FeatureId> stm_ids;
  const vision::SphericalView stm = a.StoreView(Store::kShortTerm, &stm_ids);
  EXPECT_EQ(stm_ids, (std::vector<FeatureId>{3}));
  EXPECT_EQ(stm.keypoints()[0].pixel, day.keypoints()[2].pixel);
  EXPECT_EQ(a.LongTermView().size(), 3u);
}

TEST(AdaptiveView, NewFeatureReachesLongTermAfterNPlusOneDetections) {
  memory::MemoryOptions o;
  o.stm_stages = 3;
  o.ltm_stages = 2;
  AdaptiveView a = AdaptiveView::FromTeachView(MakeView(2, 0), o);
  // Day 1: a new feature; then it is seen again every day, teach id 1 never.
  a.ApplyDay(MakeView(2, 50), Ids{FeatureId{0}, std::nullopt});
  const FeatureId fresh = 2;
  ASSERT_EQ(a.memory().Find(fresh)->store, Store::kShortTerm);
  for (int day = 2; day <= 4; ++day) {
    const memory::UpdateReport r = a.ApplyDay(MakeView(2, 50), Ids{FeatureId{0}, fresh});
    if (day < 4) {
      EXPECT_EQ(a.memory().Find(fresh)->store, Store::kShortTerm) << day;
      EXPECT_EQ(r.promoted, 0u);
    } else {
      EXPECT_EQ(r.promoted, 1u);
    }
  }
  EXPECT_EQ(a.memory().Find(fresh)->store, Store::kLongTerm);
  // Id 1 was missed 4 times with r = 2: forgotten, its row dropped.
  EXPECT_FALSE(a.memory().Contains(1));
  EXPECT_EQ(a.ids(), (std::vector<FeatureId>{0, 2}));
  EXPECT_EQ(a.features().size(), 2u);
  EXPECT_EQ(Tag(a, 2), 51);  // the row of its first sighting
}

TEST(AdaptiveView, ForgottenShortTermFeatureLeavesWithinTwoDays) {
  AdaptiveView a = AdaptiveView::FromTeachView(MakeView(1, 0), {});
  a.ApplyDay(MakeView(2, 10), Ids{FeatureId{0}, std::nullopt});  // id 1 enters STM S1
  ASSERT_TRUE(a.memory().Contains(1));
  a.ApplyDay(MakeView(1, 10), Ids{FeatureId{0}});  // missed at S1: forgotten
  EXPECT_FALSE(a.memory().Contains(1));
  EXPECT_EQ(a.features().size(), 1u);
  // Identities are never reused.
  a.ApplyDay(MakeView(2, 10), Ids{FeatureId{0}, std::nullopt});
  EXPECT_EQ(a.ids(), (std::vector<FeatureId>{0, 2}));
}

// Detections from the day's other views of the node (views_per_node): a
// stored feature seen only there is rehearsed / advanced like one of the
// chosen view, and counted once however often it is given.
TEST(AdaptiveView, AlsoDetectedFeaturesCountAsDetections) {
  AdaptiveView a = AdaptiveView::FromTeachView(MakeView(3, 0), {});
  a.ApplyDay(MakeView(2, 10), Ids{FeatureId{0}, std::nullopt});  // id 3 enters STM S1
  ASSERT_EQ(a.memory().Find(3)->stage, 1);
  // Chosen view sees id 0 only; the other views saw 1, 3, 0 and 1 again.
  const std::vector<FeatureId> also = {1, 3, 0, 1};
  const memory::UpdateReport r = a.ApplyDay(MakeView(1, 10), Ids{FeatureId{0}}, also);
  EXPECT_EQ(r.rehearsed, 2u);  // 0 and 1
  EXPECT_EQ(r.decayed, 1u);    // only 2 was missed everywhere
  EXPECT_EQ(r.advanced, 1u);   // 3: S1 -> S2
  EXPECT_EQ(r.added, 0u);
  EXPECT_EQ(a.memory().Find(1)->stage, 1);
  EXPECT_EQ(a.memory().Find(2)->stage, 3);  // missed on both days: S1 -> S3
  EXPECT_EQ(a.memory().Find(3)->stage, 2);
  // The same day without the other views: 1 decays, 3 is reset.
  AdaptiveView b = AdaptiveView::FromTeachView(MakeView(3, 0), {});
  b.ApplyDay(MakeView(2, 10), Ids{FeatureId{0}, std::nullopt});
  const memory::UpdateReport rb = b.ApplyDay(MakeView(1, 10), Ids{FeatureId{0}});
  EXPECT_EQ(rb.decayed, 2u);
  EXPECT_EQ(rb.forgotten_stm, 1u);
  // An identity the node does not store is an error and changes nothing.
  const AdaptiveView before = a;
  EXPECT_THROW(a.ApplyDay(MakeView(1, 10), Ids{FeatureId{0}}, std::vector<FeatureId>{42}), DataError);
  EXPECT_TRUE(a == before);
}

TEST(AdaptiveView, ApplyDayErrorsLeaveTheViewUnchanged) {
  AdaptiveView a = AdaptiveView::FromTeachView(MakeView(3, 0), {});
  const AdaptiveView before = a;
  // Sizes differ.
  EXPECT_THROW(a.ApplyDay(MakeView(2, 0), Ids{FeatureId{0}}), DataError);
  // Unknown identity.
  EXPECT_THROW(a.ApplyDay(MakeView(1, 0), Ids{FeatureId{7}}), DataError);
  // Repeated identity.
  EXPECT_THROW(a.ApplyDay(MakeView(2, 0), Ids{FeatureId{1}, FeatureId{1}}), DataError);
  // Other camera / detector.
  EXPECT_THROW(
      a.ApplyDay(MakeView(1, 0, vision::EquirectCamera::SquarePixels(128, 64)), Ids{std::nullopt}),
      DataError);
  EXPECT_THROW(a.ApplyDay(MakeView(1, 0, kCamera, vision::DetectorKind::kOrb), Ids{std::nullopt}),
               DataError);
  EXPECT_TRUE(a == before);
}

TEST(AdaptiveView, EmptyDayViewMissesEverything) {
  AdaptiveView a = AdaptiveView::FromTeachView(MakeView(2, 0), {});
  const memory::UpdateReport r = a.ApplyDay(MakeView(0, 0), Ids{});
  EXPECT_EQ(r.decayed, 2u);
  EXPECT_EQ(a.memory().Count(Store::kLongTerm), 2u);
}

TEST(AdaptiveView, FromPartsRejectsInconsistentParts) {
  const AdaptiveView a = AdaptiveView::FromTeachView(MakeView(3, 0), {});
  EXPECT_TRUE(AdaptiveView::FromParts(a.memory(), a.ids(), a.features(), a.next_id()) == a);
  EXPECT_THROW(AdaptiveView::FromParts(a.memory(), {0, 1}, a.features(), 3), DataError);
  EXPECT_THROW(AdaptiveView::FromParts(a.memory(), {0, 1, 5}, a.features(), 6), DataError);
  EXPECT_THROW(AdaptiveView::FromParts(a.memory(), a.ids(), a.features(), 2), DataError);
}

}  // namespace
}  // namespace evermap::map
