#include "live_update.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <utility>

#include "evermap/core/error.h"
#include "evermap/core/file_lock.h"
#include "evermap/core/time.h"
#include "evermap/map/daily_update.h"
#include "evermap/map/daily_update_stream.h"
#include "evermap/map/map_bundle.h"
#include "map_update_common.h"

namespace evermap::app {
namespace {

// The bundle's lock, taken before the bundle is read (as `map update`: a
// missing bundle is reported before any lock file is made).
FileLock LockExisting(const std::string& map_path, bool wait, AppContext& ctx) {
  map::LocateBundle(map_path);
  return LockForUpdate(map_path, wait, ctx);
}

// The first instant of `day` (daily_update.h DayNumber).
Ticks DayStart(int64_t day, double day_boundary_h) {
  constexpr Ticks kTicksPerHour = 3600 * kTicksPerSecond;
  return day * 24 * kTicksPerHour + static_cast<Ticks>(std::llround(day_boundary_h * static_cast<double>(kTicksPerHour)));
}

}  // namespace

struct LiveUpdate::Impl {
  Impl(const std::string& path, const std::string& ini, const MapConfig& c, bool wait, Output out,
       AppContext& context)
      : map_path(path),
        config(c),
        output(out),
        ctx(context),
        lock(LockExisting(path, wait, context)),
        hybrid(map::LoadBundle(path)),
        camera(CheckUpdateConfig(c, hybrid, ini, path, context)),
        teach_day(map::DayNumber(hybrid.created, c.pipeline.update.day_boundary_h)),
        stream(hybrid, c.pipeline) {}

  void Report(const map::DayUpdate& d, const char* at) {
    const bool save = !d.skipped;
    if (save) {
      map::SaveBundle(hybrid, map_path);
      ++saves;
      ++applied;
    } else {
      ++skipped;
    }
    nlohmann::json j = DayUpdateJson(d, teach_day);
    uint64_t added = 0, promoted = 0, forgotten = 0;
    for (const map::NodeUpdate& n : d.nodes) {
      added += n.record.added;
      promoted += n.record.promoted;
      forgotten += n.record.forgotten;
    }
    if (output.text != nullptr) {
      std::ostream& o = *output.text;
      PrintDayUpdate(o, j, "update ");
      if (save) {
        o << "saved " << map_path << " (day " << j["day_since_teach"].get<int64_t>() << ": added " << added
          << ", promoted " << promoted << ", forgotten " << forgotten << ")\n";
      } else {
        o << "nothing to apply; " << map_path << " unchanged\n";
      }
      o << std::flush;
    }
    if (output.json_lines != nullptr) {
      j["event"] = "update";
      j["at"] = at;
      j["map"] = map_path;
      j["saved"] = save;
      j["start"] = FormatIsoUtc(DayStart(d.day, config.pipeline.update.day_boundary_h));
      j["nodes_updated"] = d.nodes.size();
      j["added"] = added;
      j["promoted"] = promoted;
      j["forgotten"] = forgotten;
      *output.json_lines << j.dump() << std::endl;
    }
  }

  std::string map_path;
  MapConfig config;
  Output output;
  AppContext& ctx;
  FileLock lock;  // first in, last out: held while the map is read, updated and saved
  map::HybridMap hybrid;
  vision::EquirectCamera camera;
  int64_t teach_day = 0;
  map::DailyUpdateStream stream;
  uint64_t applied = 0;
  uint64_t skipped = 0;
  uint64_t saves = 0;
};

LiveUpdate::LiveUpdate(const std::string& map_path, const std::string& map_ini, const MapConfig& config,
                       bool wait, Output output, AppContext& ctx)
    : impl_(std::make_unique<Impl>(map_path, map_ini, config, wait, output, ctx)) {}

LiveUpdate::~LiveUpdate() = default;

const map::HybridMap& LiveUpdate::map() const { return impl_->hybrid; }
const vision::EquirectCamera& LiveUpdate::camera() const { return impl_->camera; }

map::LocaliseResult LiveUpdate::Add(map::Keyframe keyframe) {
  const Ticks stamp = keyframe.stamp;
  map::DailyUpdateStream::Added a = impl_->stream.Add(std::move(keyframe));
  if (a.closed) impl_->Report(*a.closed, "boundary");
  if (a.late) {
    impl_->ctx.logger.Warn("panorama " + FormatIsoUtc(stamp) + " arrived after the update of its day (day " +
                           std::to_string(a.day - impl_->teach_day + 1) + "): localised, not used");
  }
  return std::move(a.localised);
}

void LiveUpdate::Finish() {
  if (std::optional<map::DayUpdate> d = impl_->stream.Close()) impl_->Report(*d, "exit");
}

std::string LiveUpdate::Summary() const {
  std::string s = "updates: " + std::to_string(impl_->applied) + (impl_->applied == 1 ? " day" : " days") +
                  " applied, " + std::to_string(impl_->skipped) + " skipped";
  if (impl_->stream.late() > 0) s += ", " + std::to_string(impl_->stream.late()) + " late panoramas not used";
  s += "; " + impl_->map_path +
       (impl_->saves > 0 ? " saved " + std::to_string(impl_->saves) + (impl_->saves == 1 ? " time" : " times")
                         : std::string(" unchanged"));
  return s;
}

}  // namespace evermap::app
