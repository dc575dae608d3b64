// Resumable Table I runs (table1_experiment.h): the output folder records
// which stages a run completed, and keeps what the later stages need, so an
// interrupted run (SIGINT, SIGTERM, a crash, a full disk) shows what it
// finished and `--resume` continues after the last completed stage instead
// of starting over.
//
// The stages, in order: "training" (the patrol week, both builders, fitted),
// "next_day" and "far_day" (the two test days, both modalities), "report".
// Files, in the output folder:
//   progress.json             written atomically at the start and after every
//                             stage: {"format": "evermap table1 progress",
//                             "version": 1, "settings": {...}, "completed":
//                             [stage names, in order], "complete": bool,
//                             "training": {figures}, "wall_s": {...}}
//   checkpoint/images.evpl    the fitted image-feature places
//                             (temporal/feature_place_file.h)
//   checkpoint/occupancy.evtm the fitted temporal octrees
//                             (temporal/temporal_map.h)
//   checkpoint/next_day.evt1, far_day.evt1
//                             a test day's results, both modalities: an
//                             evermap container (core/container.h) of kind
//                             "EVT1", version 1, one chunk "HRZN" per
//                             modality (images, then occupancy):
//       VarU64 frames, VarU64 K orders, K × (VarI64 order, VarU64 labelled,
//       VarU64 errors), VarU64 P places, K × P × (P + 1) VarU64 confusion
//       counts, VarU64 T trials, T × (I64 stamp, VarI64 order, VarU64
//       order_index (< K), String truth, String chosen, F64Vector distances
//       (≤ P)). Doubles are stored as they are, so a resumed run writes
//       the very CSVs an uninterrupted one does.
// Every file is written atomically (a stage is listed only once its files
// are in place) and validated on load (DataError naming the file).
//
// Folder policy: a fresh run needs a missing or empty folder; an existing
// non-empty folder is refused (UsageError naming it and what progress.json
// says it holds) unless resuming. Resuming needs the same settings (the
// options and the caller's fingerprint of its input files); a mismatch is a
// UsageError naming the first differing setting. Resuming in a missing or
// empty folder starts a fresh run. Nothing in the folder is ever deleted.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "evermap/eval/table1_experiment.h"
#include "evermap/temporal/feature_place_file.h"
#include "evermap/temporal/temporal_map.h"

namespace evermap::eval {

enum class Table1Stage : size_t { kTraining = 0, kNextDay = 1, kFarDay = 2, kReport = 3 };
inline constexpr std::array<const char*, 4> kTable1StageNames = {"training", "next_day", "far_day", "report"};

// The fitted maps the test days read.
struct Table1Maps {
  temporal::FeaturePlaceFile images;
  temporal::TemporalMap occupancy;
};

class Table1Checkpoint {
 public:
  // See the folder policy above. `fingerprint` identifies the inputs the
  // options do not (e.g. the hashes of the INI and world files); it is
  // stored and compared as given. Creates the folder if it is missing.
  static Table1Checkpoint Open(const std::string& folder, bool resume, const Table1Options& options,
                               const std::string& fingerprint);

  const std::string& folder() const { return folder_; }
  bool resumed() const { return !completed_.empty(); }
  bool Done(Table1Stage stage) const;
  // The completed stages' names, in order.
  std::vector<std::string> completed() const;

  // Training: the maps and the result's training figures (training_frames,
  // build, wall_s[0..1]).
  void SaveTraining(const Table1Maps& maps, const Table1Result& result);
  // Loads the maps (their runtime options set from `features`) and fills the
  // same figures into `result`.
  Table1Maps LoadTraining(const temporal::FeaturePlaceConfig& features, Table1Result& result) const;
  // A test day (horizon 0 or 1): result.results[*][h] and wall_s[2 + h].
  void SaveTestDay(size_t horizon, const Table1Result& result);
  void LoadTestDay(size_t horizon, Table1Result& result) const;
  // After the report is written: the run is complete.
  void MarkReportWritten();

 private:
  Table1Checkpoint() = default;
  void Complete(Table1Stage stage);
  void WriteProgress() const;
  std::string Path(const std::string& name) const;

  std::string folder_;
  std::string settings_;  // JSON text of the settings object
  std::vector<Table1Stage> completed_;
  std::string training_;  // JSON text of the training figures, once done
  std::array<double, 4> wall_s_{};
};

}  // namespace evermap::eval
