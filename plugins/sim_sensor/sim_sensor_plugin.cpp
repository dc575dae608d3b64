// libevermap_sim_sensor.so: the simulator as a driver plugin for MRPT's
// rawlog-grabber (`rawlog-grabber -p libevermap_sim_sensor.so live.ini`).
// rawlog-grabber 2.5.8 loads each -p library with
// mrpt::system::loadPluginModules (dlopen) and calls nothing in it, so the
// registration has to run when the library is loaded: a static initialiser
// is MRPT's plugin mechanism, the one place where evermap uses one.
#include "evermap/sim/sim_sensor.h"

namespace {

struct RegisterOnLoad {
  RegisterOnLoad() { evermap::sim::RegisterSimSensorDriver(); }
};
const RegisterOnLoad kRegisterOnLoad;

}  // namespace
