// The simulator test of issue 16 for the image modality: spectral feature
// places built from a 3-day patrol of the simulated office (every 30
// minutes: 144 observations per place) localise the images of the next day
// (another seed: other standing offsets and odometry noise) at least as well
// with every spectral order as with the static map (order 0), and the best
// order strictly better. The whole pipeline runs as the CLI runs it: the
// simulator streamed in-process (as recorded, so the images carry the JPEG
// of a rawlog), frames assigned to places by odometry, ground truth only in
// the evaluation. One ctest entry (the recording is the expensive part).
//
// What it shows, measured (shipped options, rule top_k with k = 500): errors
// 50/48/47/45/46 of 384 for orders 0..4, every one an image in which no place
// verified a correspondence (dark night images). It has no short variant: at
// 60-minute patrols orders 1 and 3 err once more than the static map (29 vs
// 28 of 192), so the sanitizer pass runs it in full too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "evermap/core/ini.h"
#include "evermap/core/time.h"
#include "evermap/eval/feature_localisation.h"
#include "evermap/eval/place_labels.h"
#include "evermap/sim/sim_source.h"
#include "evermap/sim/world.h"
#include "evermap/temporal/place_feature_frames.h"
#include "evermap/temporal/temporal_map.h"
#include "test_files.h"

namespace evermap::temporal {
namespace {

constexpr int kPeriodMin = 30;
constexpr uint64_t kSlotsPerDay = 1440 / kPeriodMin;

sim::SimulatorSource Patrol(const sim::World& world, const std::string& start, int days, uint64_t seed) {
  sim::RigOptions rig;
  rig.panorama.width = 32;  // the panorama is not used here
  rig.panorama.height = 8;
  sim::RecordOptions o;
  o.seed = seed;
  o.patrol_period_min = kPeriodMin;
  o.threads = 2;
  sim::RecordRequest request;
  request.scenario = sim::Scenario::kPatrol;
  request.start = ParseIsoUtc(start);
  request.days = days;
  return sim::SimulatorSource(world, rig, o, request);
}

TEST(FeaturePlacesSim, SpectralOrdersLocaliseTheNextDayAtLeastAsWellAsTheStaticMap) {
  const sim::World world = sim::World::Load((evermap::testing::SourceDir() / "ini/worlds/office.ini").string());
  const auto places_ini = config::IniFile::Load((evermap::testing::SourceDir() / "ini/places.ini").string());
  const std::vector<PlaceDef> places = LoadPlaces(places_ini);

  // Build: every frame must land on the place the robot was sent to.
  FeaturePlaceBuilder builder(places, FeaturePlaceConfig{}, ImageFrameOptions{});
  sim::SimulatorSource training = Patrol(world, "2026-11-02T00:00", 3, 1);
  eval::PlaceLabels labels;
  uint64_t frames = 0, assigned_right = 0;
  training.Run(
      [&](const io::SourceItem& item) {
        const auto frame = ImageFrameOf(*item.observation, item.odometry, ImageFrameOptions{});
        if (!frame) return;
        ++frames;
        const ImageFrameOutcome out = builder.Add(*frame);
        if (out.place >= 0 && places[static_cast<size_t>(out.place)].name == labels.current()) ++assigned_right;
      },
      labels.Visitor());
  ASSERT_EQ(frames, 3u * kSlotsPerDay * 8);
  EXPECT_EQ(assigned_right, frames);
  const FeaturePlaceFile file = builder.Finish();
  ASSERT_EQ(file.map.size(), 8u);
  EXPECT_EQ(file.images.size(), 8u);
  for (const FeaturePlace& p : file.map.places()) {
    EXPECT_EQ(p.observation_count(), 3u * kSlotsPerDay) << p.name();
    EXPECT_GT(p.feature_count(), 100u) << p.name();
    EXPECT_LE(p.feature_count(), static_cast<size_t>(file.map.config().model.max_features)) << p.name();
    std::printf("%s: %zu features, %zu KiB\n", p.name().c_str(), p.feature_count(), p.Memory().total() / 1024);
  }

  // Localise the next day.
  sim::SimulatorSource test = Patrol(world, "2026-11-05T00:00", 1, 2);
  eval::FeatureLocalisationRequest request;
  request.orders = {0, 1, 2, 3, 4};
  uint64_t chosen_none = 0, wrong_place = 0;
  const eval::TemporalLocalisationReport report =
      eval::EvaluateFeatureLocalisation(test, file.map, request, [&](const eval::LocalisationTrial& t) {
        if (t.correct()) return;
        (t.chosen == "none" ? chosen_none : wrong_place)++;
      });
  ASSERT_EQ(report.frames, kSlotsPerDay * 8);
  for (const eval::OrderErrors& e : report.per_order) {
    EXPECT_EQ(e.labelled, report.frames);
    std::printf("order %d: %llu/%llu = %.3f\n", e.order, static_cast<unsigned long long>(e.errors),
                static_cast<unsigned long long>(e.labelled), e.rate());
  }
  std::printf("errors: %llu with no correspondence at any place (none), %llu at a wrong place\n",
              static_cast<unsigned long long>(chosen_none), static_cast<unsigned long long>(wrong_place));
  const uint64_t static_errors = report.per_order[0].errors;
  uint64_t best = static_errors;
  for (size_t k = 1; k < report.per_order.size(); ++k) {
    EXPECT_LE(report.per_order[k].errors, static_errors) << "order " << report.per_order[k].order;
    best = std::min(best, report.per_order[k].errors);
  }
  EXPECT_LT(best, static_errors);
}

}  // namespace
}  // namespace evermap::temporal
