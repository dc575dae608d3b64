// Every INI file shipped in ini/ loads through the strict reader, and every
// section in it is read and validated by the component that owns it.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/io/rawlog_scan.h"
#include "evermap/spectral/nonuniform_model.h"
#include "evermap/spectral/uniform_model.h"
#include "test_files.h"

namespace evermap {
namespace {

using Loader = std::function<void(const config::IniSection&)>;

// Section name -> the options loader that owns it. A new component adds its
// section here when it ships an INI file.
const std::map<std::string, Loader>& Owners() {
  static const std::map<std::string, Loader> owners = {
      {"rawlog_reader",
       [](const config::IniSection& s) { config::LoadOptions<io::RawlogScanOptions>(s); }},
      {"spectral_uniform",
       [](const config::IniSection& s) { config::LoadOptions<spectral::UniformOptions>(s); }},
      {"spectral_nonuniform",
       [](const config::IniSection& s) { config::LoadOptions<spectral::NonUniformOptions>(s); }},
  };
  return owners;
}

std::vector<std::filesystem::path> ShippedIniFiles() {
  std::vector<std::filesystem::path> files;
  for (const auto& e :
       std::filesystem::recursive_directory_iterator(evermap::testing::SourceDir() / "ini")) {
    if (e.path().extension() == ".ini") files.push_back(e.path());
  }
  return files;
}

TEST(ShippedIni, EveryFileLoadsAndValidates) {
  const auto files = ShippedIniFiles();
  ASSERT_FALSE(files.empty());
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const config::IniFile ini = config::IniFile::Load(path.string());
    ASSERT_FALSE(ini.SectionNames().empty());
    for (const std::string& name : ini.SectionNames()) {
      const auto owner = Owners().find(name);
      ASSERT_NE(owner, Owners().end()) << "no component owns [" << name << "]";
      EXPECT_NO_THROW(owner->second(ini.Section(name)));
    }
    EXPECT_NO_THROW(ini.ExpectAllConsumed());
  }
}

TEST(ShippedIni, RawlogDefaultsMatchTheCode) {
  const auto ini =
      config::IniFile::Load((evermap::testing::SourceDir() / "ini/rawlog.ini").string());
  const auto shipped = config::LoadOptions<io::RawlogScanOptions>(ini.Section("rawlog_reader"));
  const io::RawlogScanOptions defaults;
  EXPECT_EQ(shipped.decoder_memory_mb, defaults.decoder_memory_mb);
  EXPECT_EQ(shipped.stall_timeout_s, defaults.stall_timeout_s);
}

TEST(ShippedIni, SpectralDefaultsMatchTheCode) {
  const auto ini =
      config::IniFile::Load((evermap::testing::SourceDir() / "ini/spectral.ini").string());
  EXPECT_EQ(config::LoadOptions<spectral::UniformOptions>(ini.Section("spectral_uniform")),
            spectral::UniformOptions{});
  const auto n = config::LoadOptions<spectral::NonUniformOptions>(ini.Section("spectral_nonuniform"));
  const spectral::NonUniformOptions d;
  EXPECT_EQ(n.base_period_s, d.base_period_s);
  EXPECT_EQ(n.harmonics, d.harmonics);
  EXPECT_EQ(n.order, d.order);
  EXPECT_EQ(n.min_span_periods, d.min_span_periods);
}

TEST(ShippedIni, RawlogOptionsRejectBadValues) {
  const auto ini = config::IniFile::FromString(
      "[rawlog_reader]\ndecoder_memory_mb = 12xyz\n", "inline.ini");
  try {
    config::LoadOptions<io::RawlogScanOptions>(ini.Section("rawlog_reader"));
    FAIL() << "accepted 12xyz";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("inline.ini"), std::string::npos) << what;
    EXPECT_NE(what.find("decoder_memory_mb"), std::string::npos) << what;
    EXPECT_NE(what.find("12xyz"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace evermap
