// Occupancy localisation (the default score) on simulated patrols of the
// office: a training week patrolled every 30 minutes builds the map, a test
// day patrolled as often is localised with orders 0..4. The simulator's
// ground-truth place labels are read here (evaluation) only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "evermap/core/ini.h"
#include "evermap/eval/place_labels.h"
#include "evermap/sim/sim_source.h"
#include "evermap/sim/world.h"
#include "evermap/temporal/localisation.h"
#include "evermap/temporal/map_builder.h"
#include "evermap/temporal/range_frames.h"
#include "test_files.h"

namespace evermap::temporal {
namespace {

struct LabelledFrame {
  RangeFrame frame;
  std::string place;  // ground truth (evaluation only)
};

std::vector<LabelledFrame> RecordPatrol(const std::string& start, int days, uint64_t seed, int period_min) {
  const sim::World world = sim::World::Load((evermap::testing::SourceDir() / "ini/worlds/office.ini").string());
  sim::RigOptions rig;
  rig.panorama.width = 32;  // the panorama is not used here
  rig.panorama.height = 8;
  sim::RecordOptions o;
  o.seed = seed;
  o.patrol_period_min = period_min;
  o.threads = 2;
  sim::RecordRequest request;
  request.scenario = sim::Scenario::kPatrol;
  request.start = ParseIsoUtc(start);
  request.days = days;
  sim::SimulatorSource source(world, rig, o, request);
  std::vector<LabelledFrame> frames;
  eval::PlaceLabels places;
  source.Run(
      [&](const io::SourceItem& item) {
        if (auto f = RangeFrameOf(*item.observation, item.odometry)) frames.push_back({std::move(*f), places.current()});
      },
      places.Visitor());
  return frames;
}

class PatrolLocalisation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto ini = config::IniFile::Load((evermap::testing::SourceDir() / "ini/places.ini").string());
    OctreeOptions octree;
    octree.resolution_m = 0.25;
    TemporalMapBuilder builder(LoadPlaces(ini), octree, RegistrationOptions{});
    const auto training = RecordPatrol("2026-11-02T00:00", 7, 1, 30);
    for (const LabelledFrame& f : training) {
      const FrameOutcome out = builder.Add(f.frame);
      if (out.place >= 0) {
        ++assigned_;
        if (builder.places()[static_cast<size_t>(out.place)].def().name == f.place) ++assigned_right_;
        if (out.registered) ++registered_;
      }
    }
    training_frames_ = training.size();
    map_ = new TemporalMap(builder.Finish());
    test_ = new std::vector<LabelledFrame>(RecordPatrol("2026-11-09T00:00", 1, 2, 30));
  }
  static void TearDownTestSuite() {
    delete map_;
    delete test_;
  }
  static TemporalMap* map_;
  static std::vector<LabelledFrame>* test_;
  static size_t training_frames_, assigned_, assigned_right_, registered_;
};

TemporalMap* PatrolLocalisation::map_ = nullptr;
std::vector<LabelledFrame>* PatrolLocalisation::test_ = nullptr;
size_t PatrolLocalisation::training_frames_ = 0, PatrolLocalisation::assigned_ = 0,
       PatrolLocalisation::assigned_right_ = 0, PatrolLocalisation::registered_ = 0;

// One test (one recording): ctest runs every test in its own process.
TEST_F(PatrolLocalisation, BuildsTheWeekAndPicksTheRightPlaceWithSpectralOrdersBeatingTheStaticMap) {
  ASSERT_EQ(training_frames_, 7u * 48 * 8);
  EXPECT_EQ(assigned_, training_frames_);
  EXPECT_EQ(assigned_right_, assigned_);  // odometry error is well below the place spacing
  EXPECT_GT(registered_, assigned_ * 8 / 10);
  ASSERT_EQ(map_->places.size(), 8u);
  for (const PlaceMap& p : map_->places) {
    EXPECT_EQ(p.stats().frames, 7u * 48) << p.name();
    EXPECT_GT(p.cell_count(), 100u) << p.name();
    EXPECT_GT(p.cells().dynamic_count(), 0u) << p.name();
  }

  const Localiser loc(*map_, RegistrationOptions{}, LocalisationOptions{});
  std::vector<int> errors(5, 0);
  std::vector<double> true_distance(5, 0.0);
  for (const LabelledFrame& f : *test_) {
    const auto observed = loc.Observe(f.frame);
    for (int order = 0; order <= 4; ++order) {
      const LocalisationResult r = loc.Score(observed, ToUnixSeconds(f.frame.stamp), order);
      ASSERT_GE(r.best, 0);
      if (map_->places[static_cast<size_t>(r.best)].name() != f.place) {
        ++errors[order];
      }
      for (size_t i = 0; i < map_->places.size(); ++i) {
        if (map_->places[i].name() == f.place) true_distance[order] += r.scores[i].distance;
      }
    }
  }
  const double n = static_cast<double>(test_->size());
  ASSERT_EQ(test_->size(), 48u * 8);
  for (int order = 0; order <= 4; ++order) {
    std::printf("order %d: error rate %.3f, mean distance at the true place %.4f\n", order, errors[order] / n,
                true_distance[order] / n);
  }
  // Order 0 is confused mostly where the geometry is ambiguous (the entrance's
  // closed door and the shelves' wall, both a flat surface ahead); no spectral
  // order does worse and the spectral orders together do better. Trained every
  // 90 minutes (112 frames a place) instead of every 30, orders 2-4 erred 17-19
  // of 384 against order 0's 15: too few samples for 3-4 components a cell.
  EXPECT_LE(errors[0] / n, 0.08);
  int best_spectral = errors[1];
  for (int order = 1; order <= 4; ++order) {
    EXPECT_LE(errors[order], errors[0]) << "order " << order;
    best_spectral = std::min(best_spectral, errors[order]);
  }
  EXPECT_LT(best_spectral, errors[0]);
}

}  // namespace
}  // namespace evermap::temporal
