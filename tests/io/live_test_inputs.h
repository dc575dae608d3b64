// Inputs of the io tests of live sources (test_live_source.cpp,
// test_live_panorama_source.cpp): numbered images for CCameraSensor's
// image_dir grabber and a LiveConfig around sensor sections
// (tests/support/live_fixtures.h writes the sections). Header only.
#pragma once

#include <gtest/gtest.h>
#include <mrpt/img/CImage.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "evermap/core/ini.h"
#include "evermap/io/live_config.h"
#include "live_fixtures.h"
#include "test_files.h"

namespace evermap::io::testing {

// `n` grey 32x16 images `dir`/img_0000.png ... whose first pixel is the
// index, so a test can tell which image arrived.
inline void WriteIndexedImages(const std::filesystem::path& dir, int n) {
  std::filesystem::create_directories(dir);
  for (int i = 0; i < n; ++i) {
    mrpt::img::CImage image(32, 16, mrpt::img::CH_GRAY);
    for (unsigned y = 0; y < 16; ++y) {
      uint8_t* row = image.ptrLine<uint8_t>(y);
      for (unsigned x = 0; x < 32; ++x)
        row[x] = static_cast<uint8_t>(x == 0 && y == 0 ? i : 100 + x);
    }
    char name[32];
    std::snprintf(name, sizeof name, "img_%04d.png", i);
    ASSERT_TRUE(image.saveToFile((dir / name).string()));
  }
}

// The sensor sections `sensors` recording to `tmp`/run_<date>.rawlog, all
// launched at once, with a 50 ms reorder window.
inline LiveConfig TestLiveConfig(const evermap::testing::TempDir& tmp, const std::string& sensors) {
  const std::string text = "[global]\nrawlog_prefix = " + (tmp.path() / "run").string() +
                           "\ntime_between_launches = 0\nreorder_window_ms = 50\n" + sensors;
  return LiveConfig::FromIni(config::IniFile::FromString(text, "live.ini"));
}

}  // namespace evermap::io::testing
