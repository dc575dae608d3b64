#include "evermap/eval/table1_report.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "evermap/core/atomic_file.h"
#include "evermap/core/text.h"
#include "evermap/export/confusion_png.h"
#include "evermap/export/plot.h"

namespace evermap::eval {

namespace {

namespace fs = std::filesystem;

constexpr std::array<const char*, 2> kHorizonKeys = {"next_day", "far_day"};
constexpr std::array<const char*, 2> kModalityKeys = {"images", "occupancy"};

double Pct(const OrderErrors& e) { return 100.0 * e.rate(); }

uint64_t NoneCount(const HorizonResult& r, size_t k) {
  uint64_t none = 0;
  for (const auto& row : r.confusion[k]) none += row.back();
  return none;
}

// Index of the best (lowest error) order among the spectral ones (order > 0);
// -1 if there is none.
int BestSpectral(const HorizonResult& r) {
  int best = -1;
  for (size_t k = 0; k < r.per_order.size(); ++k) {
    if (r.per_order[k].order == 0) continue;
    if (best < 0 || r.per_order[k].errors < r.per_order[static_cast<size_t>(best)].errors) best = static_cast<int>(k);
  }
  return best;
}

int StaticIndex(const HorizonResult& r) {
  for (size_t k = 0; k < r.per_order.size(); ++k) {
    if (r.per_order[k].order == 0) return static_cast<int>(k);
  }
  return -1;
}

std::string HorizonName(const Table1Result& r, size_t h) {
  return h == 0 ? "next day" : std::to_string(r.options.far_offset_days) + " days later";
}

std::string Cell(const HorizonResult& r, size_t k, double paper) {
  std::string s = FormatFixed(Pct(r.per_order[k]), 1) + " %";
  s += paper >= 0 ? " / " + FormatFixed(paper, 0) + " %" : " / -";
  return s;
}

std::string Markdown(const Table1Result& r, const Table1ReportContext& c) {
  std::ostringstream md;
  const Table1Options& o = r.options;
  md << "# Table I: topological localisation with spectral maps (" << c.world_name << ")\n\n";
  md << "Krajník et al., IROS 2014, §V: " << o.train_days << " days of patrols every " << o.patrol_period_min
     << " minutes from " << FormatIsoUtc(o.start) << " (" << r.training_frames << " RGB-D observations, "
     << r.places.size() << " places), then every observation of the test days " << FormatIsoUtc(r.test_days[0])
     << " (next day) and " << FormatIsoUtc(r.test_days[1]) << " (" << o.far_offset_days
     << " days later) localised with both modalities at each order.\n\n";
  md << "Command: `" << c.command << "`\n\n";
  md << "## Overall localisation error, measured / paper\n\n";
  md << "| model | order | images, next day | images, " << HorizonName(r, 1) << " | occupancy, next day | occupancy, "
     << HorizonName(r, 1) << " |\n|---|---|---|---|---|---|\n";
  for (size_t k = 0; k < o.orders.size(); ++k) {
    const int order = o.orders[k];
    md << "| " << (order == 0 ? "static" : "spectral") << " | " << (order == 0 ? "-" : std::to_string(order));
    for (size_t m = 0; m < 2; ++m) {
      for (size_t h = 0; h < 2; ++h) md << " | " << Cell(r.results[m][h], k, PaperErrorPct(Modality(m), h, order));
    }
    md << " |\n";
  }
  md << "\nThe paper's columns are November (next day) and February (about three months later).\n\n";
  md << "## Best spectral order against the static map\n\n| modality | horizon | static | best spectral (order) | "
        "ratio | paper ratio | target ≤ 2/3 |\n|---|---|---|---|---|---|---|\n";
  for (size_t m = 0; m < 2; ++m) {
    for (size_t h = 0; h < 2; ++h) {
      const HorizonResult& hr = r.results[m][h];
      const int s = StaticIndex(hr), b = BestSpectral(hr);
      if (s < 0 || b < 0) continue;
      const double st = Pct(hr.per_order[static_cast<size_t>(s)]), be = Pct(hr.per_order[static_cast<size_t>(b)]);
      const double ratio = st > 0 ? be / st : 0.0;
      double paper_best = 1e9;
      for (int order = 1; order <= 4; ++order) paper_best = std::min(paper_best, PaperErrorPct(Modality(m), h, order));
      const double paper_ratio = paper_best / PaperErrorPct(Modality(m), h, 0);
      md << "| " << kModalityNames[m] << " | " << HorizonName(r, h) << " | " << FormatFixed(st, 1) << " % | "
         << FormatFixed(be, 1) << " % (" << hr.per_order[static_cast<size_t>(b)].order << ") | "
         << (st > 0 ? FormatFixed(ratio, 2) : "-") << " | " << FormatFixed(paper_ratio, 2) << " | "
         << (st > 0 && ratio <= 2.0 / 3.0 ? "met" : "not met") << " |\n";
    }
  }
  md << "\n## How the errors split\n\nAn error is a wrong place or \"none\": no place could be scored (image "
        "features: not one tentative correspondence with any place's predicted set; occupancy: too few "
        "common cells).\n\n| modality | horizon | order | errors | of them none |\n|---|---|---|---|---|\n";
  for (size_t m = 0; m < 2; ++m) {
    for (size_t h = 0; h < 2; ++h) {
      const HorizonResult& hr = r.results[m][h];
      for (size_t k = 0; k < hr.per_order.size(); ++k) {
        md << "| " << kModalityNames[m] << " | " << HorizonName(r, h) << " | " << hr.per_order[k].order << " | "
           << hr.per_order[k].errors << "/" << hr.per_order[k].labelled << " | " << NoneCount(hr, k) << " |\n";
      }
    }
  }
  md << "\n## Training, per place\n\n| place | observations | image features | feature memory | occupancy cells | "
        "dynamic cells |\n|---|---|---|---|---|---|\n";
  for (const PlaceBuildFigures& b : r.build) {
    md << "| " << b.name << " | " << b.observations << " | " << b.features << " | "
       << FormatFixed(static_cast<double>(b.feature_bytes) / 1024.0, 0) << " KiB | " << b.cells << " | "
       << b.dynamic_cells << " |\n";
  }
  md << "\n## Files\n\n- `table1.csv`, `summary.json`: the figures above\n- `error_vs_order.png`: error against "
        "order, both modalities and horizons, the paper's figures as markers\n";
  for (size_t m = 0; m < 2; ++m) {
    for (size_t h = 0; h < 2; ++h) {
      md << "- `confusion_" << kModalityKeys[m] << "_" << kHorizonKeys[h] << ".png`: " << kModalityNames[m] << ", "
         << HorizonName(r, h) << ", one panel per order (rows: true place, columns: chosen)\n";
    }
  }
  md << "- `trials_<images|occupancy>_<next_day|far_day>.csv`: every trial, the columns of `temporal localise "
        "--csv` (stamp, order, truth, chosen, correct, the score per place)\n";
  md << "- `progress.json`, `checkpoint/`: the completed stages and what `--resume` continues from (the fitted "
        "maps `images.evpl`, `occupancy.evtm`, the test days' results)\n";
  for (const KeptRawlog& k : r.rawlogs) {
    md << "- `" << fs::path(k.path).filename().string() << "` (in `" << fs::path(k.path).parent_path().filename().string()
       << "/`): the run as a rawlog, " << k.entries << " entries, " << FormatFixed(static_cast<double>(k.bytes) / 1e6, 1)
       << " MB, images external in `" << fs::path(k.images_dir).filename().string() << "/` (" << k.image_files
       << " files, " << FormatFixed(static_cast<double>(k.image_bytes) / 1e6, 1) << " MB)\n";
  }
  if (!r.resumed_stages.empty()) {
    md << "\nResumed: ";
    for (size_t i = 0; i < r.resumed_stages.size(); ++i) md << (i ? ", " : "") << r.resumed_stages[i];
    md << " loaded from the checkpoint of an earlier run (their wall times are that run's).\n";
  }
  md << "\n## Notes\n\n- Image features: upright ORB on the RGB image (the paper's CenSurE/BRIEF are not in Debian's "
        "OpenCV), matched to each place's predicted set and verified by epipolar geometry; the place with most "
        "verified correspondences wins (on equal counts, most tentative ones).\n- Occupancy: the spectral octree of "
        "each place, the frame aligned by ICP, scored by `[temporal_localisation] score` (default: the "
        "log-likelihood ratio of the observed cells under the predicted p(t), highest wins; `hamming`: normalised "
        "Hamming distance over the cells both observe).\n- Wall time: training "
     << FormatFixed(r.wall_s[0], 1) << " s (rendering and both builders), fitting " << FormatFixed(r.wall_s[1], 1)
     << " s, test days " << FormatFixed(r.wall_s[2], 1) << " s and " << FormatFixed(r.wall_s[3], 1) << " s; total "
     << FormatFixed(r.total_wall_s, 1) << " s.\n";
  return md.str();
}

std::string Csv(const Table1Result& r) {
  std::string csv = "modality,horizon,test_day,order,frames,labelled,errors,error_pct,none,paper_error_pct\n";
  for (size_t m = 0; m < 2; ++m) {
    for (size_t h = 0; h < 2; ++h) {
      const HorizonResult& hr = r.results[m][h];
      for (size_t k = 0; k < hr.per_order.size(); ++k) {
        const OrderErrors& e = hr.per_order[k];
        const double paper = PaperErrorPct(Modality(m), h, e.order);
        csv += std::string(kModalityKeys[m]) + "," + kHorizonKeys[h] + "," + FormatIsoUtc(r.test_days[h]).substr(0, 10) +
               "," + std::to_string(e.order) + "," + std::to_string(hr.frames) + "," + std::to_string(e.labelled) +
               "," + std::to_string(e.errors) + "," + FormatFixed(Pct(e), 2) + "," + std::to_string(NoneCount(hr, k)) +
               "," + (paper >= 0 ? FormatFixed(paper, 0) : "") + "\n";
      }
    }
  }
  return csv;
}

std::string Json(const Table1Result& r, const Table1ReportContext& c) {
  nlohmann::ordered_json j;
  j["experiment"] = "table1";
  j["command"] = c.command;
  j["world"] = c.world_name;
  j["start"] = FormatIsoUtc(r.options.start);
  j["train_days"] = r.options.train_days;
  j["patrol_period_min"] = r.options.patrol_period_min;
  j["far_offset_days"] = r.options.far_offset_days;
  j["seed"] = r.options.seed;
  j["training_frames"] = r.training_frames;
  j["test_days"] = {FormatIsoUtc(r.test_days[0]), FormatIsoUtc(r.test_days[1])};
  j["places"] = r.places;
  for (size_t m = 0; m < 2; ++m) {
    nlohmann::ordered_json jm;
    for (size_t h = 0; h < 2; ++h) {
      const HorizonResult& hr = r.results[m][h];
      nlohmann::ordered_json jh;
      jh["frames"] = hr.frames;
      jh["orders"] = nlohmann::ordered_json::array();
      for (size_t k = 0; k < hr.per_order.size(); ++k) {
        const OrderErrors& e = hr.per_order[k];
        const double paper = PaperErrorPct(Modality(m), h, e.order);
        jh["orders"].push_back({{"order", e.order},
                                {"labelled", e.labelled},
                                {"errors", e.errors},
                                {"error_pct", Pct(e)},
                                {"none", NoneCount(hr, k)},
                                {"paper_error_pct", paper >= 0 ? nlohmann::ordered_json(paper) : nullptr},
                                {"confusion", hr.confusion[k]}});
      }
      const int s = StaticIndex(hr), b = BestSpectral(hr);
      if (s >= 0 && b >= 0) {
        jh["best_spectral_order"] = hr.per_order[static_cast<size_t>(b)].order;
        const double st = Pct(hr.per_order[static_cast<size_t>(s)]);
        jh["best_over_static"] = st > 0 ? nlohmann::ordered_json(Pct(hr.per_order[static_cast<size_t>(b)]) / st)
                                        : nlohmann::ordered_json(nullptr);
      }
      jm[kHorizonKeys[h]] = jh;
    }
    j[kModalityKeys[m]] = jm;
  }
  j["build"] = nlohmann::ordered_json::array();
  for (const PlaceBuildFigures& b : r.build) {
    j["build"].push_back({{"place", b.name},
                          {"observations", b.observations},
                          {"features", b.features},
                          {"feature_bytes", b.feature_bytes},
                          {"cells", b.cells},
                          {"dynamic_cells", b.dynamic_cells}});
  }
  j["wall_s"] = {{"training", r.wall_s[0]},
                 {"fitting", r.wall_s[1]},
                 {"next_day", r.wall_s[2]},
                 {"far_day", r.wall_s[3]},
                 {"total", r.total_wall_s}};
  j["resumed_stages"] = r.resumed_stages;
  j["rawlogs"] = nlohmann::ordered_json::array();
  for (const KeptRawlog& k : r.rawlogs) {
    j["rawlogs"].push_back({{"path", k.path},
                            {"entries", k.entries},
                            {"bytes", k.bytes},
                            {"images_dir", k.images_dir},
                            {"image_files", k.image_files},
                            {"image_bytes", k.image_bytes}});
  }
  return j.dump(2) + "\n";
}

void WritePlot(const Table1Result& r, const std::string& path) {
  const std::array<std::array<uint8_t, 3>, 4> colours = {
      {{31, 119, 180}, {174, 199, 232}, {214, 39, 40}, {255, 152, 150}}};
  std::vector<exporting::PlotSeries> series;
  for (size_t m = 0; m < 2; ++m) {
    for (size_t h = 0; h < 2; ++h) {
      exporting::PlotSeries measured, paper;
      measured.label = std::string(kModalityNames[m]) + ", " + HorizonName(r, h);
      measured.rgb = colours[2 * m + h];
      paper.label = "paper: " + std::string(kModalityNames[m]) + (h == 0 ? ", Nov" : ", Feb");
      paper.rgb = colours[2 * m + h];
      paper.style = exporting::PlotSeries::Style::kMarkers;
      paper.thickness = 3;
      for (const OrderErrors& e : r.results[m][h].per_order) {
        measured.x.push_back(e.order);
        measured.y.push_back(Pct(e));
        const double p = PaperErrorPct(Modality(m), h, e.order);
        if (p >= 0) {
          paper.x.push_back(e.order);
          paper.y.push_back(p);
        }
      }
      series.push_back(std::move(measured));
      series.push_back(std::move(paper));
    }
  }
  exporting::PlotOptions o;
  o.title = "Localisation error against model order (0 = static)";
  o.x_label = "model order";
  o.y_label = "error %";
  o.width = 1000;
  o.height = 560;
  o.x_min = -0.3;
  o.x_max = r.options.orders.empty() ? 4.3 : *std::max_element(r.options.orders.begin(), r.options.orders.end()) + 0.3;
  exporting::WritePlotPng(path, series, o);
}

}  // namespace

double PaperErrorPct(Modality modality, size_t horizon, int order) {
  if (order < 0 || order >= static_cast<int>(kPaperTable1.size()) || horizon > 1) return -1.0;
  return kPaperTable1[static_cast<size_t>(order)][static_cast<size_t>(modality) * 2 + horizon];
}

void WriteTable1Report(const Table1Result& r, const Table1ReportContext& c, const std::string& folder) {
  const fs::path dir(folder);
  for (size_t m = 0; m < 2; ++m) {
    for (size_t h = 0; h < 2; ++h) {
      std::vector<exporting::ConfusionPanel> panels;
      const HorizonResult& hr = r.results[m][h];
      for (size_t k = 0; k < hr.per_order.size(); ++k) {
        const int order = hr.per_order[k].order;
        panels.push_back({order == 0 ? "static" : "order " + std::to_string(order), hr.confusion[k]});
      }
      exporting::WriteConfusionPng(
          (dir / ("confusion_" + std::string(kModalityKeys[m]) + "_" + kHorizonKeys[h] + ".png")).string(), r.places,
          panels);
    }
  }
  for (size_t m = 0; m < 2; ++m) {
    for (size_t h = 0; h < 2; ++h) {
      std::string csv = LocalisationCsvHeader(r.places);
      for (const LocalisationTrial& t : r.results[m][h].trials) csv += LocalisationCsvRow(t);
      WriteFileAtomically((dir / ("trials_" + std::string(kModalityKeys[m]) + "_" + kHorizonKeys[h] + ".csv")).string(),
                          csv);
    }
  }
  WritePlot(r, (dir / "error_vs_order.png").string());
  WriteFileAtomically((dir / "table1.csv").string(), Csv(r));
  WriteFileAtomically((dir / "summary.json").string(), Json(r, c));
  WriteFileAtomically((dir / "report.md").string(), Markdown(r, c));
}

}  // namespace evermap::eval
