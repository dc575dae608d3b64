// Fixture of the simulator-as-driver tests (test_sim_sensor.cpp,
// test_shared_simulation.cpp): runs each test from the source tree, so that
// `world = office` is ini/worlds/office.ini, with the simulator's driver
// registered with MRPT. Header only.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>

#include "evermap/sim/sim_sensor.h"
#include "test_files.h"

namespace evermap::sim::testing {

class InSourceDir : public ::testing::Test {
 protected:
  void SetUp() override {
    previous_ = std::filesystem::current_path();
    std::filesystem::current_path(evermap::testing::SourceDir());
    RegisterSimSensorDriver();
  }
  void TearDown() override { std::filesystem::current_path(previous_); }

 private:
  std::filesystem::path previous_;
};

}  // namespace evermap::sim::testing
