// libFuzzer target: arbitrary bytes as INI text. Every problem must surface
// as an evermap::Error; anything else (a crash, a sanitizer report, another
// exception type escaping) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"

namespace {

using evermap::config::IniSection;
using evermap::config::Range;

// Reads `key` through every typed getter; each may legitimately refuse it.
void ReadEveryWay(const IniSection& s, const std::string& key) {
  const auto attempt = [](auto&& read) {
    try {
      read();
    } catch (const evermap::Error&) {
    }
  };
  attempt([&] { s.GetString(key); });
  attempt([&] { s.GetChoice(key, {"grid", "free"}); });
  attempt([&] { s.GetDouble(key, Range::OpenClosed(0, 100)); });
  attempt([&] { s.GetDouble(key, 1.0); });
  attempt([&] { s.GetInt(key, Range::AtLeast(-5)); });
  attempt([&] { s.GetBool(key); });
  attempt([&] { s.GetDoubleList(key, Range::NonNegative()); });
  if (key.ends_with("_deg")) attempt([&] { s.GetAngleDeg(key, Range::Closed(-180, 180)); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // $eval{} compiles expressions; keep inputs small enough to stay fast.
  if (size > 16384) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto ini = evermap::config::IniFile::FromString(text, "fuzz.ini");
    // Fixed names so that the fuzzer can find the interesting paths...
    if (auto s = ini.OptionalSection("s")) {
      for (const char* key : {"a", "b_deg", "list"}) ReadEveryWay(*s, key);
    }
    // ...and whatever the input itself contains.
    for (const std::string& name : ini.SectionNames()) {
      if (name.size() % 2 == 0) continue;  // leave some sections unread
      const IniSection s = ini.Section(name);
      const std::vector<std::string> keys = s.Keys();
      for (size_t i = 0; i < keys.size(); i += 2) ReadEveryWay(s, keys[i]);
    }
    ini.ExpectAllConsumed();
  } catch (const evermap::Error&) {
    // Rejecting bad input with a message is the expected outcome.
  }
  return 0;
}
