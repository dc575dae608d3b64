// The Table I experiment of Krajník et al. (IROS 2014, §V) in the simulated
// office: patrol the 8 places every patrol_period_min for train_days (the
// paper: every 10 minutes for a week, ~1000 observations per place), build
// both modalities from that one stream - spectral image feature places
// (temporal/place_feature_frames.h) and spectral occupancy octrees
// (temporal/map_builder.h) - then localise every observation of two test
// days, the day right after the training and one far_offset_days later
// (the paper: three months), with both modalities at each order, scoring
// against the simulator's ground-truth place labels.
//
// Steps (each streams the simulator in-process, as recorded: the images carry
// the JPEG of a rawlog, so the figures are those of `evermap places/temporal
// build + localise` on the same recordings):
//   1. training: one patrol run of train_days from `start` (seed), every
//      RGB-D observation fed to both builders (assignment by odometry);
//      then both are fitted;
//   2. each test day: one patrol run of 1 day (seed + 1, seed + 2: other
//      standing offsets and odometry noise), every RGB-D observation scored
//      by both modalities at every order (FeatureTrialScorer,
//      TemporalTrialScorer), with the per-place confusion counts.
// Deterministic for given inputs (the renderer's thread count does not
// change the observations).
//
// Optional outputs (Table1Outputs): stages saved as they finish and skipped
// when a checkpoint already holds them (table1_checkpoint.h: resuming gives
// the result an uninterrupted run gives), and the three runs also kept as
// rawlogs with external images.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "evermap/core/time.h"
#include "evermap/eval/temporal_localisation.h"
#include "evermap/sim/recorder.h"
#include "evermap/sim/rig_options.h"
#include "evermap/sim/world.h"
#include "evermap/temporal/feature_place_options.h"
#include "evermap/temporal/place_feature_frames.h"
#include "evermap/temporal/temporal_options.h"

namespace evermap::eval {

struct Table1Options {
  Ticks start = 0;               // first training day (00:00 UTC)
  int train_days = 7;
  int patrol_period_min = 10;
  int far_offset_days = 91;      // the second test day, days after the first (13 weeks: same weekday)
  std::vector<int> orders = {0, 1, 2, 3, 4};
  uint64_t seed = 1;             // training patrol; the test days use seed + 1 and seed + 2
  int threads = 2;               // rendering threads
  // Message naming the first violated rule, or nullopt.
  std::optional<std::string> Validate() const;
};

// Both modalities' options (ini/places_features.ini, ini/temporal.ini).
struct Table1Config {
  temporal::FeaturePlaceConfig features;
  temporal::ImageFrameOptions frames;
  temporal::OctreeOptions octree;
  temporal::RegistrationOptions registration;
  temporal::LocalisationOptions localisation;
};

enum Modality : size_t { kImages = 0, kOccupancy = 1 };
inline constexpr std::array<const char*, 2> kModalityNames = {"image features", "occupancy grids"};

// One modality on one test day.
struct HorizonResult {
  uint64_t frames = 0;
  std::vector<OrderErrors> per_order;  // by requested order
  // confusion[k][truth][chosen]: trials of order k; chosen == places.size()
  // is "none" (no place could be scored).
  std::vector<std::vector<std::vector<uint32_t>>> confusion;
  // Every trial (labelled or not), in stream order, orders interleaved: the
  // rows of trials_<modality>_<horizon>.csv.
  std::vector<LocalisationTrial> trials;
};

struct PlaceBuildFigures {
  std::string name;
  uint64_t observations = 0;
  uint64_t features = 0;        // image modality
  uint64_t feature_bytes = 0;   // FeaturePlace::Memory().total()
  uint64_t cells = 0;           // occupancy modality
  uint64_t dynamic_cells = 0;
};

// A rawlog written beside the run (Table1Outputs::rawlog_dir).
struct KeptRawlog {
  std::string path;
  std::string images_dir;
  uint64_t entries = 0;
  uint64_t bytes = 0;        // the rawlog file
  uint64_t image_files = 0;
  uint64_t image_bytes = 0;  // the files in images_dir
};

struct Table1Result {
  Table1Options options;
  std::vector<std::string> places;  // index order of the confusion matrices
  std::array<Ticks, 2> test_days{};  // next day, far day
  std::array<std::array<HorizonResult, 2>, 2> results;  // [modality][horizon]
  uint64_t training_frames = 0;
  std::vector<PlaceBuildFigures> build;
  std::array<double, 4> wall_s{};  // training + building, fitting, test day 1, test day 2
  double total_wall_s = 0.0;       // this run's, plus the stages loaded from a checkpoint
  std::vector<std::string> resumed_stages;  // loaded from the checkpoint, not run
  std::vector<KeptRawlog> rawlogs;          // written by this run, in stage order
};

class Table1Checkpoint;  // table1_checkpoint.h

struct Table1Outputs {
  // Saves each stage as it finishes and loads (instead of running) the
  // stages it already holds. May be null.
  Table1Checkpoint* checkpoint = nullptr;
  // Non-empty: the runs this call streams are also written to
  // <rawlog_dir>/train.rawlog, next_day.rawlog, far_day.rawlog (created),
  // images external in <stem>_Images as JPEG at the rig's jpeg_quality -
  // the very bytes the streamed images were decoded from, so pipelines
  // reading these rawlogs get the streamed observations (recorded_patrol.h).
  // A rawlog or images folder that exists already is a UsageError (before
  // that stage runs).
  std::string rawlog_dir;
  int rawlog_gzip_level = 1;
  // Called after each stage this call runs has finished (and been saved).
  std::function<void(size_t stage)> after_stage;  // index into kTable1StageNames
};

// What the experiment is doing: a step label and its done fraction.
using Table1Progress = std::function<void(const std::string& step, double fraction)>;

// UsageError for invalid options; ConfigError for invalid configs; DataError
// if a training place received no observation (or a checkpoint is corrupt).
Table1Result RunTable1Experiment(const sim::World& world, const sim::RigOptions& rig,
                                 const sim::RecordOptions& record, const Table1Options& options,
                                 const Table1Config& config, const Table1Progress& progress = {},
                                 const Table1Outputs& outputs = {});

}  // namespace evermap::eval
