#include "evermap/eval/table1_checkpoint.h"

#include <nlohmann/json.hpp>

#include <filesystem>

#include "evermap/core/atomic_file.h"
#include "evermap/core/byte_io.h"
#include "evermap/core/container.h"
#include "evermap/core/error.h"

namespace evermap::eval {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr const char* kFormat = "evermap table1 progress";
constexpr int kVersion = 1;
constexpr uint64_t kMaxProgressBytes = 16u << 20;
constexpr FourCC kHorizonKind("EVT1");
constexpr uint32_t kHorizonVersion = 1;
constexpr FourCC kHorizonTag("HRZN");
constexpr std::array<const char*, 2> kTestDayFiles = {"checkpoint/next_day.evt1", "checkpoint/far_day.evt1"};

Json Settings(const Table1Options& o, const std::string& fingerprint) {
  return Json{{"start_ticks", o.start},
              {"train_days", o.train_days},
              {"patrol_period_min", o.patrol_period_min},
              {"far_offset_days", o.far_offset_days},
              {"orders", o.orders},
              {"seed", o.seed},
              {"inputs", fingerprint}};
}

bool EmptyOrMissing(const std::string& folder) {
  std::error_code ec;
  if (!fs::exists(folder, ec)) return true;
  if (!fs::is_directory(folder, ec)) throw UsageError("-o " + folder + ": exists and is not a folder");
  return fs::directory_iterator(folder, ec) == fs::directory_iterator{};
}

std::string Joined(const Json& names) {
  std::string s;
  for (const Json& n : names) s += (s.empty() ? "" : ", ") + (n.is_string() ? n.get<std::string>() : n.dump());
  return s.empty() ? "no stage" : s;
}

void WriteHorizon(const HorizonResult& r, ByteWriter& w) {
  w.VarU64(r.frames);
  w.VarU64(r.per_order.size());
  for (const OrderErrors& e : r.per_order) {
    w.VarI64(e.order);
    w.VarU64(e.labelled);
    w.VarU64(e.errors);
  }
  const size_t places = r.confusion.empty() ? 0 : r.confusion[0].size();
  w.VarU64(places);
  for (const auto& per_order : r.confusion) {
    for (const auto& row : per_order) {
      for (const uint32_t c : row) w.VarU64(c);
    }
  }
  w.VarU64(r.trials.size());
  for (const LocalisationTrial& t : r.trials) {
    w.I64(t.stamp);
    w.VarI64(t.order);
    w.VarU64(t.order_index);
    w.String(t.truth);
    w.String(t.chosen);
    w.F64Vector(t.distances);
  }
}

HorizonResult ReadHorizon(ByteReader& in, const Table1Options& o, size_t places, const std::string& where) {
  HorizonResult r;
  r.frames = in.VarU64();
  const uint64_t k = in.ReadCount(3, "orders");
  if (k != o.orders.size()) throw DataError(where + ": holds " + std::to_string(k) + " orders, the run has " +
                                            std::to_string(o.orders.size()));
  for (uint64_t i = 0; i < k; ++i) {
    OrderErrors e;
    e.order = static_cast<int>(in.VarI64());
    e.labelled = in.VarU64();
    e.errors = in.VarU64();
    if (e.order != o.orders[i] || e.errors > e.labelled) {
      throw DataError(where + ": order entry " + std::to_string(i) + " does not match the run's orders");
    }
    r.per_order.push_back(e);
  }
  if (in.VarU64() != places) throw DataError(where + ": the number of places does not match the world's");
  r.confusion.assign(k, std::vector<std::vector<uint32_t>>(places, std::vector<uint32_t>(places + 1, 0)));
  for (auto& per_order : r.confusion) {
    for (auto& row : per_order) {
      for (uint32_t& c : row) {
        const uint64_t v = in.VarU64();
        if (v > UINT32_MAX) throw DataError(where + ": a confusion count is out of range");
        c = static_cast<uint32_t>(v);
      }
    }
  }
  const uint64_t trials = in.ReadCount(13, "trials");
  r.trials.reserve(trials);
  for (uint64_t i = 0; i < trials; ++i) {
    LocalisationTrial t;
    t.stamp = in.I64();
    t.order = static_cast<int>(in.VarI64());
    t.order_index = in.VarU64();
    t.truth = in.String(4096);
    t.chosen = in.String(4096);
    t.distances = in.F64Vector("distances");
    if (t.order_index >= k || t.distances.size() > places) {
      throw DataError(where + ": trial " + std::to_string(i) + " is inconsistent with the run");
    }
    r.trials.push_back(std::move(t));
  }
  in.ExpectEnd();
  return r;
}

}  // namespace

Table1Checkpoint Table1Checkpoint::Open(const std::string& folder, bool resume, const Table1Options& options,
                                        const std::string& fingerprint) {
  Table1Checkpoint c;
  c.folder_ = folder;
  const Json settings = Settings(options, fingerprint);
  c.settings_ = settings.dump();
  const std::string progress = c.Path("progress.json");
  if (EmptyOrMissing(folder)) {
    fs::create_directories(folder);
    c.WriteProgress();
    return c;
  }
  std::error_code ec;
  const bool has_progress = fs::is_regular_file(progress, ec);
  Json j;
  if (has_progress) {
    const std::vector<uint8_t> bytes = ReadFileBytes(progress, kMaxProgressBytes);
    j = Json::parse(bytes.begin(), bytes.end(), nullptr, false);
    if (j.is_discarded() || !j.is_object() || j.value("format", "") != kFormat || !j.contains("completed") ||
        !j["completed"].is_array() || !j.contains("settings")) {
      throw DataError(progress + ": not a table1 progress file (expected {\"format\": \"" + std::string(kFormat) +
                      "\", ...})");
    }
    if (j.value("version", 0) != kVersion) {
      throw DataError(progress + ": version " + j["version"].dump() + ", this evermap reads version 1");
    }
  }
  if (!resume) {
    std::string holds = has_progress ? " (its progress.json lists " + Joined(j["completed"]) + " as completed)" : "";
    throw UsageError("-o " + folder + ": exists and is not empty" + holds + "; add --resume to continue the run " +
                     "recorded there, or choose a new or empty folder (nothing is deleted)");
  }
  if (!has_progress) {
    throw UsageError("--resume: " + folder + " holds no progress.json, so no table1 run to resume; choose a new or "
                     "empty folder");
  }
  const Json& stored = j["settings"];
  for (const auto& [key, value] : settings.items()) {
    if (!stored.contains(key) || stored[key] != value) {
      throw UsageError("--resume: " + progress + " was written with " + key + " = " +
                       (stored.contains(key) ? stored[key].dump() : "nothing") + ", this run has " + value.dump() +
                       "; resume with the same settings, or start in a new folder");
    }
  }
  for (size_t i = 0; i < j["completed"].size(); ++i) {
    if (i > 3 || j["completed"][i] != kTable1StageNames[i]) {
      throw DataError(progress + ": \"completed\" must list stages in the order training, next_day, far_day, report");
    }
    c.completed_.push_back(static_cast<Table1Stage>(i));
  }
  if (c.Done(Table1Stage::kTraining)) {
    if (!j.contains("training") || !j["training"].is_object()) throw DataError(progress + ": no training figures");
    c.training_ = j["training"].dump();
  }
  if (j.contains("wall_s") && j["wall_s"].is_object()) {
    for (size_t s = 0; s < 4; ++s) {
      const char* keys[] = {"training", "fitting", "next_day", "far_day"};
      if (j["wall_s"].contains(keys[s]) && j["wall_s"][keys[s]].is_number()) c.wall_s_[s] = j["wall_s"][keys[s]];
    }
  }
  return c;
}

bool Table1Checkpoint::Done(Table1Stage stage) const {
  for (const Table1Stage s : completed_) {
    if (s == stage) return true;
  }
  return false;
}

std::vector<std::string> Table1Checkpoint::completed() const {
  std::vector<std::string> names;
  for (const Table1Stage s : completed_) names.emplace_back(kTable1StageNames[static_cast<size_t>(s)]);
  return names;
}

std::string Table1Checkpoint::Path(const std::string& name) const { return (fs::path(folder_) / name).string(); }

void Table1Checkpoint::WriteProgress() const {
  Json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["settings"] = Json::parse(settings_);
  j["completed"] = completed();
  j["complete"] = Done(Table1Stage::kReport);
  if (!training_.empty()) j["training"] = Json::parse(training_);
  j["wall_s"] = {{"training", wall_s_[0]}, {"fitting", wall_s_[1]}, {"next_day", wall_s_[2]}, {"far_day", wall_s_[3]}};
  WriteFileAtomically(Path("progress.json"), j.dump(2) + "\n");
}

void Table1Checkpoint::Complete(Table1Stage stage) {
  if (!Done(stage)) completed_.push_back(stage);
  WriteProgress();
}

void Table1Checkpoint::SaveTraining(const Table1Maps& maps, const Table1Result& result) {
  fs::create_directories(Path("checkpoint"));
  temporal::SaveFeaturePlaceFile(maps.images.map, maps.images.images, Path("checkpoint/images.evpl"));
  temporal::SaveTemporalMap(maps.occupancy, Path("checkpoint/occupancy.evtm"));
  Json t;
  t["frames"] = result.training_frames;
  t["build"] = Json::array();
  for (const PlaceBuildFigures& b : result.build) {
    t["build"].push_back({{"name", b.name},
                          {"observations", b.observations},
                          {"features", b.features},
                          {"feature_bytes", b.feature_bytes},
                          {"cells", b.cells},
                          {"dynamic_cells", b.dynamic_cells}});
  }
  t["files"] = {"checkpoint/images.evpl", "checkpoint/occupancy.evtm"};
  training_ = t.dump();
  wall_s_[0] = result.wall_s[0];
  wall_s_[1] = result.wall_s[1];
  Complete(Table1Stage::kTraining);
}

Table1Maps Table1Checkpoint::LoadTraining(const temporal::FeaturePlaceConfig& features, Table1Result& result) const {
  Table1Maps maps{temporal::LoadFeaturePlaceFile(Path("checkpoint/images.evpl")),
                  temporal::LoadTemporalMap(Path("checkpoint/occupancy.evtm"))};
  maps.images.map.SetRuntimeOptions(features);
  const std::string progress = Path("progress.json");
  const Json t = Json::parse(training_);
  try {
    result.training_frames = t.at("frames").get<uint64_t>();
    result.build.clear();
    for (const Json& b : t.at("build")) {
      result.build.push_back({b.at("name").get<std::string>(), b.at("observations").get<uint64_t>(),
                              b.at("features").get<uint64_t>(), b.at("feature_bytes").get<uint64_t>(),
                              b.at("cells").get<uint64_t>(), b.at("dynamic_cells").get<uint64_t>()});
    }
  } catch (const nlohmann::json::exception& e) {
    throw DataError(progress + ": training figures: " + e.what());
  }
  if (result.build.size() != result.places.size() || maps.occupancy.places.size() != result.places.size()) {
    throw DataError(progress + ": the training figures do not match the world's " +
                    std::to_string(result.places.size()) + " places");
  }
  result.wall_s[0] = wall_s_[0];
  result.wall_s[1] = wall_s_[1];
  return maps;
}

void Table1Checkpoint::SaveTestDay(size_t horizon, const Table1Result& result) {
  ContainerWriter file(kHorizonKind, kHorizonVersion);
  for (size_t m = 0; m < 2; ++m) {
    ByteWriter w;
    WriteHorizon(result.results[m][horizon], w);
    file.Add(kHorizonTag, std::move(w));
  }
  fs::create_directories(Path("checkpoint"));
  file.WriteFile(Path(kTestDayFiles[horizon]));
  wall_s_[2 + horizon] = result.wall_s[2 + horizon];
  Complete(horizon == 0 ? Table1Stage::kNextDay : Table1Stage::kFarDay);
}

void Table1Checkpoint::LoadTestDay(size_t horizon, Table1Result& result) const {
  const std::string path = Path(kTestDayFiles[horizon]);
  const Container file = Container::ReadFile(path, kHorizonKind, kHorizonVersion);
  const auto chunks = file.Chunks(kHorizonTag);
  if (chunks.size() != 2) throw DataError(path + ": expected 2 \"HRZN\" chunks, found " + std::to_string(chunks.size()));
  for (size_t m = 0; m < 2; ++m) {
    ByteReader in = file.Reader(chunks[m]);
    result.results[m][horizon] = ReadHorizon(in, result.options, result.places.size(), file.Describe(chunks[m]));
  }
  result.wall_s[2 + horizon] = wall_s_[2 + horizon];
}

void Table1Checkpoint::MarkReportWritten() { Complete(Table1Stage::kReport); }

}  // namespace evermap::eval
