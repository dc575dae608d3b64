// A plugin whose robot does nothing but count: how often it was created and
// destroyed, and what create was given (read back by the test through the
// extra exported functions; the library stays loaded, RTLD_NODELETE).
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/nav/reactive/CRobot2NavInterface.h>

#include <string>

#include "evermap/navigation/robot_plugin_abi.h"

#define FIXTURE_EXPORT extern "C" __attribute__((visibility("default")))

namespace {

int g_created = 0;
int g_destroyed = 0;
std::string g_last_args;

class CountingRobot final : public mrpt::nav::CRobot2NavInterface {
 public:
  bool getCurrentPoseAndSpeeds(mrpt::math::TPose2D&, mrpt::math::TTwist2D&, mrpt::system::TTimeStamp&,
                               mrpt::math::TPose2D&, std::string&) override {
    return false;
  }
  bool changeSpeeds(const mrpt::kinematics::CVehicleVelCmd&) override { return false; }
  bool stop(bool) override { return true; }
  mrpt::kinematics::CVehicleVelCmd::Ptr getEmergencyStopCmd() override { return getStopCmd(); }
  mrpt::kinematics::CVehicleVelCmd::Ptr getStopCmd() override {
    auto cmd = std::make_shared<mrpt::kinematics::CVehicleVelCmd_DiffDriven>();
    cmd->setToStop();
    return cmd;
  }
  bool senseObstacles(mrpt::maps::CSimplePointsMap&, mrpt::system::TTimeStamp&) override { return false; }
};

}  // namespace

extern "C" int evermap_robot_plugin_abi_version() { return EVERMAP_ROBOT_PLUGIN_ABI_VERSION; }
extern "C" mrpt::nav::CRobot2NavInterface* evermap_create_robot(const char* ini_file, const char* section, char*,
                                                                size_t) {
  ++g_created;
  g_last_args = std::string(ini_file) + "|" + section;
  return new CountingRobot;
}
extern "C" void evermap_destroy_robot(mrpt::nav::CRobot2NavInterface* robot) {
  ++g_destroyed;
  delete robot;
}

FIXTURE_EXPORT int evermap_fixture_created() { return g_created; }
FIXTURE_EXPORT int evermap_fixture_destroyed() { return g_destroyed; }
FIXTURE_EXPORT const char* evermap_fixture_last_args() { return g_last_args.c_str(); }
