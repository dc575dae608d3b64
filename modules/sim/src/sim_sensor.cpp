#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/img/CImage.h>

#include <filesystem>
#include <stdexcept>

#include "environment_sensors.h"
#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/sim/environment.h"
#include "evermap/sim/robot.h"
#include "observation_builder.h"
#include "record_internal.h"
#include "sim_sensor_driver.h"

IMPLEMENTS_GENERIC_SENSOR(CEvermapSimSensor, evermap::sim)

namespace evermap::sim {
namespace {

mrpt::obs::CObservation::Ptr Copy(const mrpt::obs::CObservation& o) {
  return std::dynamic_pointer_cast<mrpt::obs::CObservation>(o.duplicateGetSmartPtr());
}

const char* ScenarioName(SimSensorScenario s) {
  switch (s) {
    case SimSensorScenario::kTeach: return "teach";
    case SimSensorScenario::kRoute: return "route";
    case SimSensorScenario::kPatrol: return "patrol";
    case SimSensorScenario::kRobot: break;
  }
  return "robot";
}

}  // namespace

void RegisterSimSensorDriver() { CEvermapSimSensor::doRegister(); }

struct CEvermapSimSensor::RobotSensing {
  // Keeps copies of what DriveLog logs (its objects are temporaries).
  class Collect final : public ObservationSink {
   public:
    explicit Collect(const CEvermapSimSensor& owner) : owner_(owner) {}
    void Add(const mrpt::obs::CObservation& o) override {
      if (owner_.Keep(o)) out.push_back(Copy(o));
    }
    std::vector<mrpt::obs::CObservation::Ptr> out;

   private:
    const CEvermapSimSensor& owner_;
  };

  RobotSensing(const CEvermapSimSensor& owner, std::uint64_t generation_, std::uint64_t seed)
      : generation(generation_),
        rng(seed),
        sink(owner),
        log(owner.plan_.rig, owner.plan_.record, sink, rng),
        panorama(owner.plan_.record.panorama_period_s),
        rgbd(owner.plan_.record.rgbd_period_s) {}

  std::uint64_t generation;
  std::mt19937_64 rng;
  Collect sink;
  DriveLog log;
  PeriodicSchedule panorama, rgbd;
};

CEvermapSimSensor::CEvermapSimSensor() { m_sensorLabel = options_.label; }
CEvermapSimSensor::~CEvermapSimSensor() = default;

void CEvermapSimSensor::loadConfig_sensorSpecific(const mrpt::config::CConfigFileBase& config,
                                                  const std::string& section) {
  // The section as evermap's strict reader sees it (core/ini.h): every key
  // is read here, so a key this driver does not know is reported by name.
  std::vector<std::string> keys;
  config.getAllKeys(section, keys);
  std::string text = "[" + section + "]\n";
  for (const std::string& key : keys) text += key + " = " + config.read_string(section, key, "") + "\n";
  try {
    const config::IniFile ini = config::IniFile::FromString(text, "section");
    options_ = SimSensorOptions::FromConfig(ini.Section(section));
    ini.ExpectAllConsumed();
    // Files are checked now, so a typo stops the run before any sensor starts.
    ResolveWorldPath(options_.spec.world.value_or(kDefaultWorld), "section [" + section + "] world");
    if (options_.spec.sim_ini && !options_.spec.sim_ini->empty() && !std::filesystem::exists(*options_.spec.sim_ini)) {
      throw ConfigError("section [" + section + "] sim_ini = " + config::QuoteValue(*options_.spec.sim_ini) +
                        ": no such file");
    }
  } catch (const Error& e) {
    // MRPT's loadConfig wraps this in its own exception, whose text it
    // splits at the first "] " into location and message: the bracketed
    // driver name keeps the whole message in the message part.
    throw ConfigError("[" + std::string(kSimSensorDriver) + "] " + e.what());
  }
  section_ = section;
  m_sensorLabel = options_.label;
}

void CEvermapSimSensor::initialize() {
  bool created = false;
  simulation_ = SharedSimulation::Acquire(options_.simulation, options_.spec, &created);
  plan_ = PlanSimSensor(options_, simulation_->rig(), simulation_->record());
  // As the recorder does: panoramas are stored as JPEG in rawlogs.
  mrpt::img::CImage::DISABLE_JPEG_COMPRESSION(false);
  mrpt::img::CImage::SERIALIZATION_JPEG_QUALITY(plan_.rig.panorama.jpeg_quality);
  if (options_.scenario != SimSensorScenario::kRobot) {
    const Scenario scenario = options_.scenario == SimSensorScenario::kTeach   ? Scenario::kTeach
                              : options_.scenario == SimSensorScenario::kRoute ? Scenario::kRoute
                                                                                : Scenario::kPatrol;
    // The creator starts at the configured start; a driver joining a running
    // simulation starts at its present.
    const RecordRequest request{scenario, created ? simulation_->start() : simulation_->Now(), options_.days};
    recording_ = std::make_unique<detail::PacedRecording>(
        simulation_, plan_.rig, plan_.record, request, [this](const mrpt::obs::CObservation& o) { return Keep(o); });
  }
  m_state = ssWorking;
}

bool CEvermapSimSensor::Keep(const mrpt::obs::CObservation& o) const {
  const std::string& label = o.sensorLabel;
  if (label == detail::kGroundTruthLabel || label == detail::kPlaceLabel) return options_.ground_truth;
  const SimSensorSet& s = plan_.sensors;
  if (label == plan_.rig.panorama.label) return s.panorama;
  if (label == plan_.rig.rgbd.label) return s.rgbd;
  if (label == plan_.rig.sonar.label) return s.sonar;
  if (label == plan_.rig.laser.label) return s.laser;
  if (label == plan_.rig.odometry.label) return s.odometry;
  return true;
}

void CEvermapSimSensor::doProcess() {
  if (!simulation_) throw std::logic_error(std::string(kSimSensorDriver) + ": doProcess() before initialize()");
  if (recording_ && simulation_->robot_attached()) recording_.reset();  // a robot base took over
  if (recording_) {
    const auto due = recording_->TakeDue(simulation_->Now());
    for (const auto& o : due) appendObservation(o);
    delivered_ += due.size();
    // The end is reported by a call that delivers nothing: MRPT's grabber
    // collects a sensor's queue only after doProcess() returns.
    if (!due.empty() || !recording_->finished()) return;
    if (auto error = recording_->error()) throw std::runtime_error("the simulator failed: " + *error);
    throw std::runtime_error(std::string("the simulated ") + ScenarioName(options_.scenario) +
                             " scenario ended after " + std::to_string(delivered_) + " observations");
  }
  SenseAtRobot();
}

void CEvermapSimSensor::SenseAtRobot() {
  std::vector<mrpt::obs::CObservation::Ptr> out;
  simulation_->WithRobot([&](SharedSimulation::RobotView& v) {
    if (!robot_ || robot_->generation != v.generation) {
      robot_ = std::make_unique<RobotSensing>(*this, v.generation, detail::MixSeed(options_.seed, 17, v.generation));
    }
    const double t_s = v.robot.time_s();
    robot_->log.Sense(v.robot, v.environment, v.now);
    const bool pano = robot_->panorama.Due(t_s), rgbd = robot_->rgbd.Due(t_s);
    if (pano || rgbd) {
      const Renderer& renderer = v.environment.RendererAt(v.now);
      const Pose2 pose = v.robot.true_pose();
      if (pano) out.push_back(detail::RenderPanoramaObservation(renderer, pose, v.now, plan_.rig.panorama));
      if (rgbd) out.push_back(detail::RenderRgbdObservation(renderer, pose, v.now, plan_.rig.rgbd, robot_->rng));
    }
    std::swap(out, robot_->sink.out);
    out.insert(out.end(), robot_->sink.out.begin(), robot_->sink.out.end());
    robot_->sink.out.clear();
  });
  for (auto& o : out) {
    appendObservation(o);
    ++delivered_;
  }
}

}  // namespace evermap::sim
