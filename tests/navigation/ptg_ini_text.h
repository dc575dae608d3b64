// The shipped ini/navigation.ini as text, for the PTG option tests to load
// and to edit one line at a time (test_ptg_avoidance.cpp); the whole file is
// checked against every built-in default in test_navigation_config.cpp.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "test_files.h"

namespace evermap::navigation::testing {

inline std::string ShippedNavigationIni() {
  std::ifstream in(evermap::testing::SourceDir() / "ini/navigation.ini");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace evermap::navigation::testing
