// report.md of the episodic experiment and the writer of the whole folder
// (episodic_report.h).
#include "evermap/eval/episodic_report.h"

#include <cstdio>
#include <filesystem>

#include "episodic_plots.h"
#include "evermap/core/atomic_file.h"
#include "evermap/core/text.h"

namespace evermap::eval {
namespace {

std::string F(double v, int decimals) { return FormatFixed(v, decimals); }

std::string PlusMinus(double mean, double std, int decimals) { return F(mean, decimals) + " ± " + F(std, decimals); }

std::string Markdown(const EpisodicResult& result, const EpisodicSummary& s, const ReportContext& context,
                     bool parcel_plot) {
  const PaperFigures paper;
  const RobotSummary& st = s.static_robot;
  const RobotSummary& ad = s.adaptive_robot;
  const size_t runs = result.runs.size() / 2;
  std::string md;
  md += "# Episodic navigation experiment: static vs adaptive spherical views\n\n";
  md += "Reproduces Dayoub, Cielniak & Duckett §6 in evermap's simulated office (`" + context.world_name +
        "`): a teach run on " + FormatIsoUtc(result.teach_time) + " builds a " +
        std::to_string(result.taught.nodes.size()) + "-node map, then route " + navigation::RouteText(result.route) +
        " is driven closed loop by visual heading " + std::to_string(runs) +
        " times on weekdays at varied times of day, by two robots from the same teach map and the same start pose: "
        "the **static** robot uses the teach views (never updated), the **adaptive** robot the STM/LTM memory, "
        "updated every night from its own run.\n\n";
  md += "Command: `" + context.command + "`\n\n";
  md += "Figures are over the runs from " + FormatIsoUtc(s.counted_from) + " on (after the first week, " +
        std::to_string(st.runs) + " runs per robot), scored on the true trajectories against the teach run's true "
        "path.\n\n";
  md += "## Results beside the paper\n\n";
  md += "| figure | paper | evermap static | evermap adaptive |\n|---|---|---|---|\n";
  md += "| best-view similarity (matches, mean ± std over runs × nodes) | " +
        PlusMinus(paper.static_similarity_mean, paper.static_similarity_std, 1) + " static, " +
        PlusMinus(paper.adaptive_similarity_mean, paper.adaptive_similarity_std, 1) + " adaptive | " +
        PlusMinus(st.best_view_similarity_mean, st.best_view_similarity_std, 1) + " | " +
        PlusMinus(ad.best_view_similarity_mean, ad.best_view_similarity_std, 1) + " |\n";
  md += "| adaptive / static best-view similarity | " +
        F(paper.adaptive_similarity_mean / paper.static_similarity_mean, 2) + " | | " + F(s.best_view_ratio, 2) + " |\n";
  md += "| similarity along the whole path (every panorama vs the current node) | — | " +
        PlusMinus(st.path_similarity_mean, st.path_similarity_std, 1) + " | " +
        PlusMinus(ad.path_similarity_mean, ad.path_similarity_std, 1) + " (ratio " + F(s.path_ratio, 2) + ") |\n";
  md += "| trajectory length L [m] | " + PlusMinus(paper.length_mean_m, paper.length_std_m, 1) + " | " +
        PlusMinus(st.length_mean_m, st.length_std_m, 2) + " | " + PlusMinus(ad.length_mean_m, ad.length_std_m, 2) +
        " |\n";
  md += "| L coefficient of variation | " + F(100.0 * paper.length_std_m / paper.length_mean_m, 1) + " % | " +
        F(100.0 * st.length_cv, 1) + " % | " + F(100.0 * ad.length_cv, 1) + " % |\n";
  auto trend = [](const RobotSummary& r) {
    return F(r.length_slope_m_per_week, 3) + " ± " + F(r.length_slope_ci95_m_per_week, 3) + " m/week (" +
           (r.length_trend_flat ? "flat" : "not flat") + ")";
  };
  md += "| trend of L over time | does not increase | " + trend(st) + " | " + trend(ad) + " |\n";
  md += "| bending energy B_E [1/m²] | (Fig. 10, no figure given) | " +
        PlusMinus(st.bending_energy_mean, st.bending_energy_std, 3) + " | " +
        PlusMinus(ad.bending_energy_mean, ad.bending_energy_std, 3) + " |\n";
  md += "| mean lateral deviation [m] (largest) | — | " + F(st.lateral_mean_m, 3) + " (" + F(st.lateral_max_m, 2) +
        ") | " + F(ad.lateral_mean_m, 3) + " (" + F(ad.lateral_max_m, 2) + ") |\n";
  md += "| runs that reached the last node | " + std::to_string(paper.runs) + "/" + std::to_string(paper.runs) +
        " | " + std::to_string(st.runs_reached_goal) + "/" +
        std::to_string(st.runs) + " | " + std::to_string(ad.runs_reached_goal) + "/" + std::to_string(ad.runs) + " |\n";
  md += "| collisions / avoidance manoeuvres | — | " + std::to_string(st.collisions) + " / " +
        std::to_string(st.avoidance_manoeuvres) + " | " + std::to_string(ad.collisions) + " / " +
        std::to_string(ad.avoidance_manoeuvres) + " |\n\n";
  md += "Failed runs (all runs, either robot: collision, lost, timeout, or stopped short of the last node): " +
        std::to_string(st.failed) + " static, " + std::to_string(ad.failed) + " adaptive.\n\n";
  for (const EpisodicRun& r : result.runs) {
    if (r.failed()) {
      md += "- run " + std::to_string(r.index + 1) + " (" + RobotName(r.robot) + ", " + FormatIsoUtc(r.start) +
            "): " + r.failure() + "\n";
    }
  }
  md += "\n## Plots\n\n";
  md += "![similarity](similarity.png)\n\nBest-view similarity per run (per node the run's best-matching "
        "panorama against the robot's own reference view; mean ± std over the nodes) and, lighter, the similarity "
        "along the whole path. Shaded: runs while the parcel was in the office.\n\n";
  md += "![length](length.png)\n\nTrajectory length and bending energy per run.\n\n";
  md += "![trajectories](trajectories.png)\n\nEvery run's true trajectory over the floor plan, coloured by week.\n\n";
  md += "![memory](memory.png)\n\nLTM and STM sizes per node of the adaptive map, as each run found it.\n\n";
  if (parcel_plot) {
    md += "![parcel](parcel.png)\n\nThe paths of both robots while the parcel was in the office.\n\n";
  }
  md += "## Method\n\n";
  md += "- Similarity: geometrically verified matches (planar relative-pose RANSAC inliers) between a panorama and "
        "a node's reference view - the teach view for the static robot, the LTM view for the adaptive one.\n";
  md += "- Best view (the paper's metric): per node, the run's panorama with the most matches to that node, among "
        "those measured against it while it was the leg's current or next node. Path: every panorama of the run "
        "against the leg's current node.\n";
  md += "- Nightly update of the adaptive map: per node the day's best view, transferred into the node frame, "
        "drives the STM/LTM memory" +
        (context.views_per_node > 1
             ? "; the node's " + std::to_string(context.views_per_node) +
                   " best views of the day count as its detections (`[map_update] views_per_node`), new features "
                   "come from the best view only"
             : std::string(" (the paper's rule, `[map_update] views_per_node = 1`)")) +
        ".\n";
  md += "- Bending energy: curvature = turning angle / ds after resampling the trajectory every 5 cm of arc length.\n";
  md += "- Runs: `runs.csv`; summary: `summary.json`. Wall time " + F(result.wall_s, 1) + " s.\n";
  return md;
}

}  // namespace

void WriteEpisodicReport(const EpisodicResult& result, const EpisodicSummary& summary, const sim::World& world,
                         const ReportContext& context, const std::string& directory) {
  namespace fs = std::filesystem;
  const fs::path dir(directory);
  WriteFileAtomically((dir / "runs.csv").string(), RunsCsv(result, world, context));
  WriteFileAtomically((dir / "summary.json").string(), SummaryJson(result, summary, context));
  detail::WriteSimilarityPlot(result, world, context.parcel_object, directory);
  detail::WriteLengthPlot(result, world, context.parcel_object, directory);
  detail::WriteMemoryPlot(result, directory);
  const bool parcel = detail::WriteTrajectoryPlots(result, world, context.parcel_object, directory);
  WriteFileAtomically((dir / "report.md").string(), Markdown(result, summary, context, parcel));
}

}  // namespace evermap::eval
