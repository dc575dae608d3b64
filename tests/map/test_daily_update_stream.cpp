// DailyUpdateStream (daily_update_stream.h) against its definition:
// ApplyDailyUpdate on every keyframe of the same days. The map taught from
// the shipped teach run, the days are the shipped route days 2 and 29.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <vector>

#include "evermap/map/daily_update.h"
#include "evermap/map/daily_update_stream.h"
#include "evermap/map/localiser.h"
#include "evermap/map/teach.h"
#include "sim_keyframes.h"
#include "test_files.h"

namespace evermap::map {
namespace {

struct Fixture {
  HybridMap taught;
  std::vector<Keyframe> day2, day29, both;
};
Fixture* g = nullptr;

class DailyUpdateStreamTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto rawlog = [](const char* name) {
      return (evermap::testing::SourceDir() / "rawlogs" / name).string();
    };
    g = new Fixture;
    g->taught = Teach(testing::ReadSimRawlog(rawlog("teach.rawlog")).keyframes, PipelineOptions{}).map;
    g->day2 = testing::ReadSimRawlog(rawlog("route_day2.rawlog")).keyframes;
    g->day29 = testing::ReadSimRawlog(rawlog("route_day29.rawlog")).keyframes;
    g->both = g->day2;
    g->both.insert(g->both.end(), g->day29.begin(), g->day29.end());
  }
  static void TearDownTestSuite() { delete g; }
};

struct Streamed {
  HybridMap map;
  std::vector<DayUpdate> days;
  size_t most_kept = 0;
  std::vector<DailyUpdateStream::Added> added;  // without the closed days
};

Streamed Stream(const HybridMap& start, const std::vector<Keyframe>& keyframes, const PipelineOptions& o) {
  Streamed s;
  s.map = start;
  DailyUpdateStream stream(s.map, o);
  for (const Keyframe& k : keyframes) {
    DailyUpdateStream::Added a = stream.Add(k);
    if (a.closed) s.days.push_back(*a.closed);
    a.closed.reset();
    s.added.push_back(std::move(a));
    s.most_kept = std::max(s.most_kept, stream.kept());
  }
  if (std::optional<DayUpdate> d = stream.Close()) s.days.push_back(*d);
  EXPECT_FALSE(stream.Close().has_value());  // nothing open any more
  return s;
}

// Everything but NodeUpdate::keyframe, which the stream numbers within the day.
void ExpectSameDays(const std::vector<DayUpdate>& streamed, const UpdateResult& offline,
                    const std::vector<size_t>& day_offsets) {
  ASSERT_EQ(streamed.size(), offline.days.size());
  for (size_t i = 0; i < streamed.size(); ++i) {
    SCOPED_TRACE("day " + std::to_string(i));
    const DayUpdate& a = streamed[i];
    const DayUpdate& b = offline.days[i];
    EXPECT_EQ(a.day, b.day);
    EXPECT_EQ(a.skipped, b.skipped);
    EXPECT_EQ(a.views, b.views);
    EXPECT_EQ(a.localised, b.localised);
    ASSERT_EQ(a.nodes.size(), b.nodes.size());
    for (size_t n = 0; n < a.nodes.size(); ++n) {
      SCOPED_TRACE("node " + std::to_string(b.nodes[n].node));
      EXPECT_EQ(a.nodes[n].node, b.nodes[n].node);
      EXPECT_EQ(a.nodes[n].keyframe, b.nodes[n].keyframe - day_offsets[i]);
      EXPECT_EQ(a.nodes[n].candidates, b.nodes[n].candidates);
      EXPECT_EQ(a.nodes[n].views_used, b.nodes[n].views_used);
      EXPECT_EQ(a.nodes[n].matched_stored, b.nodes[n].matched_stored);
      EXPECT_EQ(a.nodes[n].record, b.nodes[n].record);
    }
  }
}

TEST_F(DailyUpdateStreamTest, GivesTheMapOfApplyDailyUpdateWithFewKeyframesHeld) {
  for (const int views_per_node : {1, 3}) {
    SCOPED_TRACE("views_per_node " + std::to_string(views_per_node));
    PipelineOptions o;
    o.update.views_per_node = views_per_node;
    HybridMap offline = g->taught;
    const UpdateResult expected = ApplyDailyUpdate(offline, g->both, o);
    ASSERT_EQ(expected.days.size(), 2u);
    const Streamed s = Stream(g->taught, g->both, o);
    EXPECT_EQ(s.map, offline);
    ExpectSameDays(s.days, expected, {0, g->day2.size()});
    EXPECT_LE(s.most_kept, g->taught.nodes.size() * static_cast<size_t>(views_per_node) + 1);
    EXPECT_LT(s.most_kept, g->day2.size());  // candidates were dropped, the result is the same

    if (views_per_node != 1) continue;
    // Each keyframe is localised against the adaptive views of its night's
    // map: day 29's against the map after day 2.
    HybridMap after_day2 = g->taught;
    ApplyDailyUpdate(after_day2, g->day2, o);
    const Localiser night(after_day2, ViewMode::kAdaptive, o.localise, o.matching, o.pose);
    const DailyUpdateStream::Added& first29 = s.added[g->day2.size()];
    const LocaliseResult r = night.Localise(g->day29.front().view);
    EXPECT_EQ(first29.localised.best, r.best);
    EXPECT_EQ(first29.localised.similarity, r.similarity);
    EXPECT_EQ(first29.localised.yaw_rad, r.yaw_rad);
    EXPECT_EQ(first29.day, expected.days[1].day);
    EXPECT_FALSE(first29.late);
  }
}

TEST_F(DailyUpdateStreamTest, ADayWithoutCandidatesIsStillApplied) {
  PipelineOptions o;
  o.update.min_matches = 100000;  // no view qualifies
  HybridMap offline = g->taught;
  const UpdateResult expected = ApplyDailyUpdate(offline, g->day2, o);
  ASSERT_EQ(offline.applied_days.size(), 1u);
  const Streamed s = Stream(g->taught, g->day2, o);
  EXPECT_EQ(s.map, offline);
  ExpectSameDays(s.days, expected, {0});
  ASSERT_EQ(s.days.size(), 1u);
  EXPECT_TRUE(s.days[0].nodes.empty());
  EXPECT_EQ(s.most_kept, 1u);
}

TEST_F(DailyUpdateStreamTest, AppliedDaysAreSkippedAndLateKeyframesIgnored) {
  PipelineOptions o;
  HybridMap after_day2 = g->taught;
  ApplyDailyUpdate(after_day2, g->day2, o);

  // Day 2 again: skipped, the map unchanged.
  const Streamed again = Stream(after_day2, g->day2, o);
  EXPECT_EQ(again.map, after_day2);
  ASSERT_EQ(again.days.size(), 1u);
  EXPECT_TRUE(again.days[0].skipped);
  EXPECT_EQ(again.days[0].views, g->day2.size());
  EXPECT_EQ(again.most_kept, 0u);

  // Day 29 with a day-2 keyframe arriving in the middle: it is localised,
  // marked late and takes no part; the map is day 29's update alone.
  std::vector<Keyframe> mixed(g->day29.begin(), g->day29.begin() + 10);
  mixed.push_back(g->day2[5]);
  mixed.insert(mixed.end(), g->day29.begin() + 10, g->day29.end());
  HybridMap offline = g->taught;
  const UpdateResult expected = ApplyDailyUpdate(offline, g->day29, o);
  const Streamed s = Stream(g->taught, mixed, o);
  ASSERT_EQ(s.days.size(), 1u);
  EXPECT_EQ(s.map, offline);
  EXPECT_TRUE(s.added[10].late);
  EXPECT_TRUE(s.added[10].localised.best.has_value());
  EXPECT_EQ(std::count_if(s.added.begin(), s.added.end(), [](const auto& a) { return a.late; }), 1);
  // A late keyframe is not one of its day's: the others keep their numbers.
  ExpectSameDays(s.days, expected, {0});
}

}  // namespace
}  // namespace evermap::map
