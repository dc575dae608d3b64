// The report of the Table I experiment (table1_experiment.h), written into
// one folder:
//   report.md      Table I measured beside the paper's (error % per model
//                  order, image features and occupancy grids, next day and
//                  far day), best order / static ratios, how the errors
//                  split (wrong place vs nothing scored), the training
//                  figures per place, the settings and the files below;
//   table1.csv     modality,horizon,test_day,order,frames,labelled,errors,
//                  error_pct,none,paper_error_pct (one row per modality,
//                  horizon and order; none = trials where no place scored);
//   summary.json   the same figures, the options, build figures and wall
//                  times, the stages a resumed run loaded, the kept rawlogs;
//   confusion_<images|occupancy>_<next_day|far_day>.png  one panel per order
//                  (export/confusion_png.h);
//   error_vs_order.png  error % against order, both modalities and
//                  horizons, the paper's figures as markers;
//   trials_<images|occupancy>_<next_day|far_day>.csv  every trial, the
//                  columns of `temporal localise --csv` (stamp,order,truth,
//                  chosen,correct,d_<place>...).
// Every file is written atomically; IoError on failure.
#pragma once

#include <array>
#include <string>

#include "evermap/eval/table1_experiment.h"

namespace evermap::eval {

// The paper's Table I (overall localisation error, %): [order][column] with
// columns images Nov, images Feb, occupancy Nov, occupancy Feb; order 0 is
// the static model.
inline constexpr std::array<std::array<double, 4>, 5> kPaperTable1 = {{
    {35, 45, 21, 17},
    {25, 26, 14, 13},
    {22, 27, 14, 8},
    {18, 24, 14, 17},
    {17, 29, 7, 17},
}};

struct Table1ReportContext {
  std::string command;     // the command line that ran the experiment
  std::string world_name;
};

// The paper's figure for a modality, horizon and order, or -1 if it has none.
double PaperErrorPct(Modality modality, size_t horizon, int order);

void WriteTable1Report(const Table1Result& result, const Table1ReportContext& context, const std::string& folder);

}  // namespace evermap::eval
