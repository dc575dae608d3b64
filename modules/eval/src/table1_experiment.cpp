#include "evermap/eval/table1_experiment.h"

#include <chrono>
#include <filesystem>

#include "evermap/core/error.h"
#include "evermap/core/options.h"
#include "evermap/eval/feature_localisation.h"
#include "evermap/eval/place_labels.h"
#include "evermap/eval/table1_checkpoint.h"
#include "evermap/io/observation_source.h"
#include "evermap/sim/sim_source.h"
#include "evermap/temporal/localisation.h"
#include "evermap/temporal/map_builder.h"
#include "evermap/temporal/place_measures.h"
#include "evermap/temporal/range_frames.h"
#include "recorded_patrol.h"

namespace evermap::eval {

namespace {

using Clock = std::chrono::steady_clock;
constexpr Ticks kDay = 86400 * kTicksPerSecond;

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// The patrol request of one run, and the rig it is rendered with.
struct PatrolRun {
  sim::RigOptions rig;
  sim::RecordOptions record;
  sim::RecordRequest request;
};

PatrolRun Patrol(const sim::RigOptions& rig, sim::RecordOptions record, const Table1Options& o, Ticks start, int days,
                 uint64_t seed) {
  // Table I reads the RGB-D camera only. The patrol rig's panorama (for the
  // episodic pipelines; 1024 x 320 by default, four times the RGB-D camera's
  // rays) is rendered at a token size; it draws no random numbers, so the
  // other sensors' observations are the same either way.
  sim::RigOptions patrol_rig = rig;
  patrol_rig.panorama.width = 32;
  patrol_rig.panorama.height = 8;
  record.seed = seed;
  record.patrol_period_min = o.patrol_period_min;
  record.threads = o.threads;
  sim::RecordRequest request;
  request.scenario = sim::Scenario::kPatrol;
  request.start = start;
  request.days = days;
  return {patrol_rig, record, request};
}

// Streams one run (and keeps it as a rawlog when the outputs ask for it).
void Stream(const sim::World& world, const PatrolRun& run, std::function<void(double)> progress,
            const Table1Outputs& outputs, const char* rawlog_name, Table1Result& result, const io::ItemVisitor& visit,
            const io::GroundTruthVisitor& ground_truth = {}) {
  std::string rawlog;
  io::RawlogWriterOptions o;
  if (!outputs.rawlog_dir.empty()) {
    std::filesystem::create_directories(outputs.rawlog_dir);
    rawlog = (std::filesystem::path(outputs.rawlog_dir) / (std::string(rawlog_name) + ".rawlog")).string();
    o.images = io::ImageStorage::kExternal;
    o.image_format = io::ExternalImageFormat::kJpeg;
    o.jpeg_quality = run.rig.panorama.jpeg_quality;  // what Record() sets for the serialisation
    o.gzip_level = outputs.rawlog_gzip_level;
  }
  const KeptRawlog kept = internal::StreamRun(world, run.rig, run.record, run.request, std::move(progress), rawlog,
                                              o, visit, ground_truth);
  if (!kept.path.empty()) result.rawlogs.push_back(kept);
}

HorizonResult EmptyResult(const Table1Options& o, size_t places) {
  HorizonResult r;
  for (const int order : o.orders) r.per_order.push_back(OrderErrors{order, 0, 0});
  r.confusion.assign(o.orders.size(),
                     std::vector<std::vector<uint32_t>>(places, std::vector<uint32_t>(places + 1, 0)));
  return r;
}

int IndexOf(const std::vector<std::string>& names, const std::string& name) {
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

std::optional<std::string> Table1Options::Validate() const {
  config::Validator v;
  v.Check(train_days >= 1 && train_days <= 366, "train_days", train_days, "must be in 1..366");
  v.Check(patrol_period_min >= 1 && 1440 % patrol_period_min == 0, "patrol_period_min", patrol_period_min,
          "must divide a day (1440 minutes)");
  v.Check(far_offset_days >= 1 && far_offset_days <= 3650, "far_offset_days", far_offset_days, "must be in 1..3650");
  v.Check(!orders.empty(), "orders", orders.size(), "must not be empty");
  for (const int k : orders) v.Check(k >= 0 && k <= 16, "orders", k, "each must be in 0..16");
  v.Check(threads >= 1 && threads <= 64, "threads", threads, "must be in 1..64");
  return v.Error();
}

Table1Result RunTable1Experiment(const sim::World& world, const sim::RigOptions& rig, const sim::RecordOptions& record,
                                 const Table1Options& options, const Table1Config& config,
                                 const Table1Progress& progress, const Table1Outputs& outputs) {
  if (auto e = options.Validate()) throw UsageError("table1 experiment: " + *e);
  for (const int k : options.orders) {
    if (k > config.features.model.max_order || k > config.octree.max_order) {
      throw UsageError("table1 experiment: order " + std::to_string(k) + " beyond a modality's max_order");
    }
  }
  const auto t_all = Clock::now();
  Table1Result result;
  result.options = options;
  std::vector<temporal::PlaceDef> defs;
  for (const sim::Place& p : world.places()) {
    defs.push_back({p.name, Pose2D{p.xy.x(), p.xy.y(), p.yaw}});
    result.places.push_back(p.name);
  }
  auto report = [&](const std::string& step) {
    return [&progress, step](double f) {
      if (progress) progress(step, f);
    };
  };

  // 1. Training: one stream into both builders (or the checkpoint's maps).
  Table1Checkpoint* checkpoint = outputs.checkpoint;
  temporal::RangeFrameOptions range_options;
  range_options.range_image_decimation = config.octree.range_image_decimation;
  double loaded_wall_s = 0.0;
  Table1Maps maps;
  if (checkpoint != nullptr && checkpoint->Done(Table1Stage::kTraining)) {
    if (progress) progress("training (from the checkpoint)", 0.0);
    maps = checkpoint->LoadTraining(config.features, result);
    result.resumed_stages.emplace_back(kTable1StageNames[0]);
    loaded_wall_s += result.wall_s[0] + result.wall_s[1];
  } else {
    auto t = Clock::now();
    temporal::FeaturePlaceBuilder images(defs, config.features, config.frames);
    temporal::TemporalMapBuilder occupancy(defs, config.octree, config.registration);
    Stream(world, Patrol(rig, record, options, options.start, options.train_days, options.seed), report("training"),
           outputs, "train", result, [&](const io::SourceItem& item) {
             if (const auto frame = temporal::ImageFrameOf(*item.observation, item.odometry, config.frames)) {
               ++result.training_frames;
               images.Add(*frame);
             }
             if (const auto frame = temporal::RangeFrameOf(*item.observation, item.odometry, range_options)) {
               occupancy.Add(*frame);
             }
           });
    result.wall_s[0] = Seconds(t);
    t = Clock::now();
    if (progress) progress("fitting", 0.0);
    maps.images = images.Finish();
    maps.occupancy = occupancy.Finish();
    result.wall_s[1] = Seconds(t);
    for (size_t i = 0; i < defs.size(); ++i) {
      const temporal::FeaturePlace& f = maps.images.map.place(i);
      const temporal::PlaceMap& o = maps.occupancy.places[i];
      if (f.observation_count() == 0) {
        throw DataError("table1 experiment: place \"" + f.name() + "\" was never observed");
      }
      const temporal::MemoryReport m = temporal::Measure(o);
      result.build.push_back({f.name(), f.observation_count(), f.feature_count(), f.Memory().total(), o.cell_count(),
                              m.dynamic_cells});
    }
    if (checkpoint != nullptr) checkpoint->SaveTraining(maps, result);
    if (outputs.after_stage) outputs.after_stage(static_cast<size_t>(Table1Stage::kTraining));
  }

  // 2. The test days.
  const temporal::Localiser localiser(maps.occupancy, config.registration, config.localisation);
  result.test_days = {options.start + options.train_days * kDay,
                      options.start + (options.train_days + options.far_offset_days) * kDay};
  const std::array<const char*, 2> steps = {"test: next day", "test: far day"};
  const std::array<Table1Stage, 2> stages = {Table1Stage::kNextDay, Table1Stage::kFarDay};
  for (size_t h = 0; h < 2; ++h) {
    if (checkpoint != nullptr && checkpoint->Done(stages[h])) {
      checkpoint->LoadTestDay(h, result);
      result.resumed_stages.emplace_back(kTable1StageNames[static_cast<size_t>(stages[h])]);
      loaded_wall_s += result.wall_s[2 + h];
      continue;
    }
    const auto t = Clock::now();
    FeatureLocalisationRequest fr;
    fr.orders = options.orders;
    fr.frames = config.frames;
    FeatureTrialScorer image_scorer(maps.images.map, fr);
    TemporalLocalisationRequest tr;
    tr.orders = options.orders;
    tr.frames = range_options;
    TemporalTrialScorer occupancy_scorer(maps.occupancy, localiser, tr);
    for (size_t m = 0; m < 2; ++m) result.results[m][h] = EmptyResult(options, defs.size());
    auto confusion = [&](size_t modality) {
      return [&, modality](const LocalisationTrial& trial) {
        result.results[modality][h].trials.push_back(trial);
        const int truth = IndexOf(result.places, trial.truth);
        if (truth < 0) return;
        const int chosen = IndexOf(result.places, trial.chosen);
        const size_t c = chosen < 0 ? defs.size() : static_cast<size_t>(chosen);
        ++result.results[modality][h].confusion[trial.order_index][static_cast<size_t>(truth)][c];
      };
    };
    const TrialVisitor on_image = confusion(kImages), on_occupancy = confusion(kOccupancy);
    PlaceLabels labels;
    Stream(
        world, Patrol(rig, record, options, result.test_days[h], 1, options.seed + 1 + h), report(steps[h]), outputs,
        kTable1StageNames[static_cast<size_t>(stages[h])], result,
        [&](const io::SourceItem& item) {
          image_scorer.Score(*item.observation, item.odometry, labels.current(), on_image);
          occupancy_scorer.Score(*item.observation, item.odometry, labels.current(), on_occupancy);
        },
        labels.Visitor());
    const std::array<const TemporalLocalisationReport*, 2> reports = {&image_scorer.report(),
                                                                      &occupancy_scorer.report()};
    for (size_t m = 0; m < 2; ++m) {
      result.results[m][h].frames = reports[m]->frames;
      result.results[m][h].per_order = reports[m]->per_order;
    }
    result.wall_s[2 + h] = Seconds(t);
    if (checkpoint != nullptr) checkpoint->SaveTestDay(h, result);
    if (outputs.after_stage) outputs.after_stage(static_cast<size_t>(stages[h]));
  }
  result.total_wall_s = Seconds(t_all) + loaded_wall_s;
  return result;
}

}  // namespace evermap::eval
