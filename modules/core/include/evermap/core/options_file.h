// One INI file read into the options of one command family: each command
// states which sections it reads into which options struct, in one
// declaration, and the file is then checked whole (ini.h: unknown sections
// and keys are errors naming them).
//
//   MapConfig c;
//   config::OptionsFile file(ini_path);            // "" = no file: defaults
//   file.Read("memory", c.memory)                   // optional section
//       .Read("vision_features", c.features)
//       .Accept<vision::ShortlistOptions>("vision_shortlist")
//       .Finish();
//
// Read<T> loads an optional section with LoadOptions<T> (options.h) into
// `out`, leaving `out` as it was when the section is absent. Accept<T>
// validates a section this command does not use but that belongs in the
// same file (one ini/vision.ini serves the vision and the map commands), so
// a shared file passes as it is and its mistakes are still reported. Finish()
// reports what nobody read. With no file every call is a no-op.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "evermap/core/ini.h"
#include "evermap/core/options.h"

namespace evermap::config {

class OptionsFile {
 public:
  explicit OptionsFile(const std::string& path) {
    if (!path.empty()) ini_ = IniFile::Load(path);
  }
  // An already parsed file (it shares the consumption state of `ini`).
  explicit OptionsFile(IniFile ini) : ini_(std::move(ini)) {}

  template <class Options>
  OptionsFile& Read(const std::string& section, Options& out) {
    if (auto s = Optional(section)) out = LoadOptions<Options>(*s);
    return *this;
  }
  // A section read by its own function (e.g. a model class's FromConfig).
  OptionsFile& Read(const std::string& section, const std::function<void(const IniSection&)>& read) {
    if (auto s = Optional(section)) read(*s);
    return *this;
  }
  template <class Options>
  OptionsFile& Accept(const std::string& section) {
    if (auto s = Optional(section)) LoadOptions<Options>(*s);
    return *this;
  }
  void Finish() const {
    if (ini_) ini_->ExpectAllConsumed();
  }

  // The file, for sections of other shapes (nullopt with no file).
  const std::optional<IniFile>& ini() const { return ini_; }

 private:
  std::optional<IniSection> Optional(const std::string& section) const {
    return ini_ ? ini_->OptionalSection(section) : std::nullopt;
  }
  std::optional<IniFile> ini_;
};

}  // namespace evermap::config
