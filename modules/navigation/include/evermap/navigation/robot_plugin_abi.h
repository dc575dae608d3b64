// The robot-base plugin ABI: how `evermap navigate --live ... --robot-plugin
// libmybase.so` gets a robot to drive. MRPT 2.5.8 ships no driver for a
// mobile base, so the user's base comes as a shared library exporting the
// three C functions below, which hand evermap an
// mrpt::nav::CRobot2NavInterface (the interface MRPT's own navigators use).
// evermap's loader is navigation/robot_plugin.h; a skeleton plugin to copy is
// examples/robot_plugin/. This header is the plugin author's contract.
//
// Building. Compile against the same MRPT (2.5.8, the distribution's shared
// libraries) as evermap and link mrpt-nav (and what the base needs), with
// -fPIC, C++17 or later. The CRobot2NavInterface vtable crosses the library
// boundary, so a plugin built against another MRPT version is undefined
// behaviour: the ABI version below only covers these three functions.
//
// Loading and lifetime (all on one thread, see "Threading"):
//  1. evermap dlopen()s the library (RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE:
//     every symbol must resolve at load; the plugin's symbols stay private
//     to it; MRPT's class registries live in MRPT's shared libraries, which
//     evermap has already loaded, so the plugin and evermap share them; the
//     code stays mapped after dlclose, so classes a plugin registers with
//     MRPT stay valid).
//  2. evermap_robot_plugin_abi_version() must return 1
//     (EVERMAP_ROBOT_PLUGIN_ABI_VERSION); any other value and the plugin is
//     rejected before anything else is called.
//  3. evermap_create_robot(ini_file, section, error, error_size) is called
//     once, before the sensors start. `ini_file` is the path given by
//     --robot-ini (the --live INI file when omitted: there the section needs
//     `rawlog-grabber-ignore = true`, which the plugin must then accept, so
//     that it is not taken for a sensor), `section` the name given by
//     --robot-section ("robot" by default); both are non-null NUL-terminated
//     strings. The plugin reads
//     its own keys from that section (device, baud rate, wheel base, speed
//     limits, ...) and should treat a missing required key, an unknown key
//     or a malformed value as a failure, naming the file, section and key.
//     It connects to the base and returns the interface, or returns null and
//     writes a NUL-terminated, one-line message of at most error_size - 1
//     bytes into error[0..error_size) (error_size >= 1; evermap passes 1024).
//     No exception may leave this function (catch everything, report it as
//     the message).
//  4. The interface is used for the whole run (below).
//  5. evermap_destroy_robot(robot) is called once with the pointer create
//     returned (never with null), after evermap's last call on it and after
//     the sensors have stopped, also when the run failed or was interrupted
//     (SIGINT/SIGTERM). It must stop
//     the base, release the hardware and delete the object (the plugin
//     allocated it, the plugin frees it). It must not throw. Then evermap
//     dlclose()s the library: stop any thread the plugin started before
//     returning from destroy.
//
// Threading. create, every call on the interface, and destroy come from the
// same thread (evermap's control thread), never concurrently. The plugin may
// run its own threads (serial reader, watchdog) and must synchronise them
// with those calls itself.
//
// The control loop. Every [navigation] control_period_s (0.1 s by default,
// wall time) evermap makes one control step, in which it calls, in this
// order, getCurrentPoseAndSpeeds (once to three times), senseObstacles (at
// most once) and then one of changeSpeeds / stop. Each call should return
// within a few milliseconds: answer from the latest state the base
// reported, do not wait for the next serial frame. A step that processes a
// new panorama takes longer (feature extraction and matching, on evermap's
// side), so the base holds the last command meanwhile. getNavigationTime,
// resetNavigationTimer, startWatchdog and stopWatchdog may also be called
// (MRPT's PTG navigator, [navigation] avoid = ptg); MRPT's defaults are fine.
//
// What each call must do:
//  - getCurrentPoseAndSpeeds(pose, velocity_global, timestamp, odometry,
//    frame_id): the base's ODOMETRY pose (wheel odometry integrated since
//    the base started; continuous, never corrected by a localiser: evermap
//    localises visually and steers in the odometry frame), in metres and
//    radians, MRPT's frames (x forward, y left, yaw counter-clockwise). Set
//    `pose` and `odometry` both to it; `velocity_global` is (vx, vy, omega)
//    in the same frame; `timestamp` is the time of that odometry reading on
//    mrpt::Clock (mrpt::Clock::now() when the reading arrived): evermap
//    matches it against the panoramas' capture stamps, which MRPT's camera
//    drivers take from the same clock, and uses it as the run's clock
//    (max_run_s). `frame_id` is informative ("odom"). Return false when no
//    fresh reading is available (e.g. the link is down).
//  - senseObstacles(obstacles, timestamp): obstacle points in the ROBOT frame
//    (x forward, y left, metres, origin at the point odometry reports; z is
//    ignored) from the base's range sensors (sonar ring, bumpers, laser);
//    an empty map when nothing is seen or the base has no range sensors
//    (evermap then cannot avoid obstacles). `timestamp` as above.
//  - changeSpeeds(command): the command is always a
//    mrpt::kinematics::CVehicleVelCmd_DiffDriven, lin_vel in m/s (negative =
//    backwards) and ang_vel in rad/s (counter-clockwise positive). Apply it
//    (clamping to the base's limits is fine) and hold it until the next
//    command. Return false for any other command type. A base should stop
//    by itself when no command arrives for a while (e.g. 0.5 s): evermap
//    sends one every control step, so silence means evermap has died.
//  - stop(is_emergency_stop): zero speed now (true: as hard as the base can).
//  - getStopCmd / getEmergencyStopCmd: a CVehicleVelCmd_DiffDriven set to
//    stop (setToStop()).
//
// Errors. A call that cannot be carried out returns false: evermap treats
// that as a robot failure, stops the robot and ends the run with outcome
// "robot_failure" (exit 1). Calls must not throw; if an exception escapes
// one anyway, evermap calls stop(true) and ends with that error (exit 1).
// A plugin should log what went wrong (stderr) before returning false,
// since false carries no message.
//
// Everything declared here has C linkage so that dlsym finds the names
// unmangled; the functions must be exported (default visibility).
#pragma once

#include <cstddef>

namespace mrpt::nav {
class CRobot2NavInterface;
}

// What evermap_robot_plugin_abi_version() must return for this header.
#define EVERMAP_ROBOT_PLUGIN_ABI_VERSION 1

// The declarations carry default visibility, so a plugin built with
// -fvisibility=hidden (recommended) still exports its definitions.
#define EVERMAP_ROBOT_PLUGIN_EXPORT __attribute__((visibility("default")))

extern "C" EVERMAP_ROBOT_PLUGIN_EXPORT int evermap_robot_plugin_abi_version();  // returns 1
// Creates the robot interface from the plugin's INI section; returns null and writes a
// NUL-terminated message into error[0..error_size) on failure.
extern "C" EVERMAP_ROBOT_PLUGIN_EXPORT mrpt::nav::CRobot2NavInterface* evermap_create_robot(
    const char* ini_file, const char* section, char* error, size_t error_size);
extern "C" EVERMAP_ROBOT_PLUGIN_EXPORT void evermap_destroy_robot(mrpt::nav::CRobot2NavInterface* robot);
