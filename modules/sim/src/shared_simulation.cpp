// The registry of shared simulations, their clock and their specs
// (shared_simulation.h).
#include "evermap/sim/shared_simulation.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/core/options_file.h"
#include "shared_simulation_impl.h"

namespace evermap::sim {
namespace {

namespace fs = std::filesystem;

constexpr double kMaxTimeFactor = 1000.0;

struct Registry {
  std::mutex mutex;
  std::map<std::string, std::weak_ptr<SharedSimulation>> simulations;
};

// Function-local: constructed on first use, whatever the order of static
// initialisation of the code that calls it.
Registry& TheRegistry() {
  static Registry registry;
  return registry;
}

Ticks WallNow() {
  return std::chrono::duration_cast<std::chrono::duration<Ticks, std::ratio<1, kTicksPerSecond>>>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string SameFile(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(path, ec);
  return ec ? path : p.string();
}

}  // namespace

std::string ResolveWorldPath(const std::string& world, const std::string& where) {
  if (fs::exists(world)) return world;
  if (world.find('/') == std::string::npos && fs::path(world).extension().empty()) {
    const std::string named = "ini/worlds/" + world + ".ini";
    if (fs::exists(named)) return named;
    throw ConfigError(where + " = " + config::QuoteValue(world) + ": no such file, and no " + named +
                      " (run from the evermap directory or give the path of a world file)");
  }
  throw ConfigError(where + " = " + config::QuoteValue(world) + ": no such world file");
}

SimulationSpec SimulationSpec::FromConfig(const config::IniSection& s) {
  SimulationSpec spec;
  if (s.Has("world")) {
    spec.world = s.GetString("world");
    if (spec.world->empty()) throw ConfigError(s.Where("world") + " is empty: expected a world file or name");
  }
  if (s.Has("sim_ini")) spec.sim_ini = s.GetString("sim_ini");
  if (s.Has("start")) {
    const std::string text = s.GetString("start");
    if (text != "now") {
      try {
        spec.start = ParseIsoUtc(text);
      } catch (const UsageError&) {
        throw ConfigError(s.Where("start") + " = " + config::QuoteValue(text) +
                          ": expected an ISO-8601 UTC time such as 2026-11-03T10:00, or now");
      }
    }
  }
  if (s.Has("time_factor")) spec.time_factor = s.GetDouble("time_factor", config::Range::OpenClosed(0, kMaxTimeFactor));
  return spec;
}

SharedSimulation::Impl::Impl(std::string name_, std::string world_path_, World world_, std::string sim_ini_,
                             RigOptions rig_, RecordOptions record_, Ticks start_, double time_factor_)
    : name(std::move(name_)),
      world_path(std::move(world_path_)),
      world(std::move(world_)),
      sim_ini(std::move(sim_ini_)),
      rig(std::move(rig_)),
      record(std::move(record_)),
      start(start_),
      time_factor(time_factor_),
      origin(std::chrono::steady_clock::now()),
      environment(world, rig.robot.height_m) {}

Ticks SharedSimulation::Impl::Now() const {
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - origin).count();
  return start + SecondsToTicks(wall_s * time_factor);
}

void SharedSimulation::Impl::AdvanceLocked() {
  if (!nav) return;
  const double target_s = TicksToSeconds(Now() - nav->now()) + robot->time_s();
  const double step_s = robot->options().step_s;
  while (robot->time_s() + 0.5 * step_s <= target_s) nav->Step();
}

SharedSimulation::SharedSimulation(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SharedSimulation::~SharedSimulation() = default;

std::shared_ptr<SharedSimulation> SharedSimulation::Acquire(const std::string& name, const SimulationSpec& spec,
                                                            bool* created) {
  if (name.empty()) throw ConfigError("simulation name is empty");
  Registry& registry = TheRegistry();
  const std::lock_guard lock(registry.mutex);
  if (auto running = registry.simulations[name].lock()) {
    const Impl& r = *running->impl_;
    const std::string prefix = "simulation \"" + name + "\" runs with ";
    if (spec.world && SameFile(ResolveWorldPath(*spec.world, "world")) != SameFile(r.world_path)) {
      throw ConfigError(prefix + "world " + config::QuoteValue(r.world_path) + ", not " + config::QuoteValue(*spec.world));
    }
    if (spec.sim_ini && SameFile(*spec.sim_ini) != SameFile(r.sim_ini)) {
      throw ConfigError(prefix + "sim_ini " + config::QuoteValue(r.sim_ini) + ", not " + config::QuoteValue(*spec.sim_ini));
    }
    if (spec.start && *spec.start != r.start) {
      throw ConfigError(prefix + "start " + FormatIsoUtc(r.start) + ", not " + FormatIsoUtc(*spec.start));
    }
    if (spec.time_factor && *spec.time_factor != r.time_factor) {
      throw ConfigError(prefix + "time_factor " + config::FormatNumber(r.time_factor) + ", not " +
                        config::FormatNumber(*spec.time_factor));
    }
    if (created) *created = false;
    return running;
  }
  const std::string world_path = ResolveWorldPath(spec.world.value_or(kDefaultWorld), "world");
  World world = World::Load(world_path);
  RigOptions rig;
  RecordOptions record;
  const std::string sim_ini = spec.sim_ini.value_or("");
  config::OptionsFile file(sim_ini);
  if (file.ini()) rig = RigOptions::FromIni(*file.ini());
  file.Read("sim_record", record).Finish();
  const double factor = spec.time_factor.value_or(1.0);
  if (!(factor > 0 && factor <= kMaxTimeFactor)) {
    throw ConfigError("time_factor " + config::FormatNumber(factor) + ": expected a number in (0, 1000]");
  }
  auto impl = std::make_unique<Impl>(name, world_path, std::move(world), sim_ini, rig, record,
                                     spec.start.value_or(WallNow()), factor);
  std::shared_ptr<SharedSimulation> simulation(new SharedSimulation(std::move(impl)));
  registry.simulations[name] = simulation;
  if (created) *created = true;
  return simulation;
}

std::shared_ptr<SharedSimulation> SharedSimulation::Find(const std::string& name) {
  Registry& registry = TheRegistry();
  const std::lock_guard lock(registry.mutex);
  const auto it = registry.simulations.find(name);
  return it == registry.simulations.end() ? nullptr : it->second.lock();
}

const std::string& SharedSimulation::name() const { return impl_->name; }
const World& SharedSimulation::world() const { return impl_->world; }
const std::string& SharedSimulation::world_path() const { return impl_->world_path; }
const RigOptions& SharedSimulation::rig() const { return impl_->rig; }
const RecordOptions& SharedSimulation::record() const { return impl_->record; }
Ticks SharedSimulation::start() const { return impl_->start; }
double SharedSimulation::time_factor() const { return impl_->time_factor; }
Ticks SharedSimulation::Now() const { return impl_->Now(); }

std::chrono::nanoseconds SharedSimulation::WallUntil(Ticks t) const {
  const Ticks ahead = t - Now();
  if (ahead <= 0) return std::chrono::nanoseconds(0);
  return std::chrono::nanoseconds(static_cast<int64_t>(std::ceil(TicksToSeconds(ahead) / impl_->time_factor * 1e9)));
}

bool SharedSimulation::robot_attached() const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->nav != nullptr;
}

size_t SharedSimulation::robot_collisions() const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->nav ? impl_->nav->collisions().size() : 0;
}

bool SharedSimulation::WithRobot(const std::function<void(RobotView&)>& f) {
  const std::lock_guard lock(impl_->mutex);
  if (!impl_->nav) return false;
  impl_->AdvanceLocked();
  RobotView view{impl_->nav->now(), impl_->robot_generation, *impl_->robot, impl_->environment};
  f(view);
  return true;
}

}  // namespace evermap::sim
