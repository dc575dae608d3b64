// The episodic experiment's report (issue 15 item 2), written into one
// output folder:
//   report.md      self-contained: setup, the figures beside the paper's, the
//                  plots inline, failures, method notes
//   runs.csv       one row per run and robot
//   summary.json   per robot under robots.static / robots.adaptive
//   similarity.png best-view similarity per run, static vs adaptive, mean +-
//                  std over nodes (the paper's Fig. 8), and the path similarity
//   length.png     trajectory length (Fig. 9) and bending energy per run
//   trajectories.png every run's true trajectory over the floor plan, coloured by week
//   memory.png     LTM / STM sizes per node over the runs (the adaptive map)
//   parcel.png     the paths of the runs while the parcel was there (if any)
// Files are written atomically; the folder must exist.
#pragma once

#include <string>

#include "evermap/eval/episodic_experiment.h"
#include "evermap/eval/episodic_summary.h"

namespace evermap::eval {

struct ReportContext {
  std::string command;     // the command line that ran it, for the report
  std::string world_name;
  std::string parcel_object = "box_delivery";  // world object whose presence marks the parcel days
  int views_per_node = 1;  // [map_update] views_per_node of the nightly update, for the method notes
};

// The paper's figures (Dayoub et al. §6), quoted beside evermap's.
struct PaperFigures {
  double static_similarity_mean = 170.9, static_similarity_std = 84.6;
  double adaptive_similarity_mean = 255.7, adaptive_similarity_std = 92.6;
  double length_mean_m = 19.9, length_std_m = 0.8;
  int runs = 38;
};

// runs.csv text (header + one row per run and robot).
std::string RunsCsv(const EpisodicResult& result, const sim::World& world, const ReportContext& context);
// summary.json text.
std::string SummaryJson(const EpisodicResult& result, const EpisodicSummary& summary, const ReportContext& context);

void WriteEpisodicReport(const EpisodicResult& result, const EpisodicSummary& summary, const sim::World& world,
                         const ReportContext& context, const std::string& directory);

}  // namespace evermap::eval
