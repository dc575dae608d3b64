#include "rawlog_report.h"

#include <cstdio>
#include <sstream>

#include "evermap/core/text.h"

namespace evermap::app {
namespace {

const char* StatusName(io::ScanStatus s) {
  switch (s) {
    case io::ScanStatus::kClean: return "clean";
    case io::ScanStatus::kTruncated: return "truncated";
    case io::ScanStatus::kCorrupt: return "corrupt";
  }
  return "unknown";
}

std::string Sizes(const io::SensorStats& s) {
  std::string text;
  for (const auto& [wh, n] : s.image_sizes) {
    if (!text.empty()) text += ", ";
    text += std::to_string(wh.first) + "x" + std::to_string(wh.second);
    if (s.image_sizes.size() > 1) text += " (" + std::to_string(n) + ")";
  }
  if (s.external_images > 0) {
    if (!text.empty()) text += ", ";
    text += std::to_string(s.external_images) + " external images";
  }
  if (s.max_scan_size > 0) {
    if (!text.empty()) text += ", ";
    text += s.min_scan_size == s.max_scan_size
                ? std::to_string(s.max_scan_size)
                : std::to_string(s.min_scan_size) + ".." + std::to_string(s.max_scan_size);
    text += " values/scan";
  }
  return text;
}

void Counts(std::ostringstream& out, const char* title, const std::map<std::string, uint64_t>& m) {
  if (m.empty()) return;
  out << title << ":\n";
  for (const auto& [name, n] : m) {
    char line[256];
    std::snprintf(line, sizeof(line), "  %-36s %10llu\n", name.c_str(),
                  static_cast<unsigned long long>(n));
    out << line;
  }
}

}  // namespace

nlohmann::json RawlogReportJson(const std::string& path, const io::ScanOutcome& outcome,
                                const io::RawlogSummary& summary) {
  nlohmann::json j;
  j["file"] = path;
  j["file_bytes"] = outcome.file_bytes;
  j["compressed"] = outcome.compressed;
  j["stream_bytes"] = outcome.stream_bytes;
  j["status"] = StatusName(outcome.status);
  j["message"] = outcome.message;
  if (outcome.status != io::ScanStatus::kClean) {
    j["error"] = {{"entry", outcome.error_entry}, {"offset", outcome.error_offset}};
  }
  j["format"] = io::ToString(summary.format());
  j["entries"] = summary.entries();
  j["entry_classes"] = summary.entry_classes();
  j["observation_classes"] = summary.observation_classes();
  j["action_classes"] = summary.action_classes();
  const auto [first, last] = summary.time_span();
  if (first != 0) {
    j["time"] = {{"first", FormatIsoUtc(first)},
                 {"last", FormatIsoUtc(last)},
                 {"span_s", TicksToSeconds(last - first)}};
  }
  j["sensors"] = nlohmann::json::array();
  for (const io::SensorStats& s : summary.sensors()) {
    nlohmann::json js = {{"label", s.label},         {"class", s.class_name},
                         {"count", s.count},         {"stamped", s.stamped},
                         {"span_s", s.span_s()},     {"rate_hz", s.rate_hz()},
                         {"external_images", s.external_images}};
    if (s.stamped > 0) {
      js["first"] = FormatIsoUtc(s.first);
      js["last"] = FormatIsoUtc(s.last);
    }
    js["image_sizes"] = nlohmann::json::array();
    for (const auto& [wh, n] : s.image_sizes) {
      js["image_sizes"].push_back({{"width", wh.first}, {"height", wh.second}, {"count", n}});
    }
    if (s.max_scan_size > 0) js["scan_size"] = {{"min", s.min_scan_size}, {"max", s.max_scan_size}};
    j["sensors"].push_back(js);
  }
  return j;
}

std::string RawlogReportText(const std::string& path, const io::ScanOutcome& outcome,
                             const io::RawlogSummary& summary) {
  std::ostringstream out;
  out << "rawlog:   " << path << "\n";
  out << "size:     " << outcome.file_bytes << " bytes";
  if (outcome.compressed) out << " (gzip; " << outcome.stream_bytes << " bytes uncompressed)";
  out << "\n";
  out << "status:   "
      << (outcome.status == io::ScanStatus::kClean ? "clean end of file" : outcome.message) << "\n";
  out << "format:   " << io::ToString(summary.format()) << "\n";
  out << "entries:  " << summary.entries() << "\n";
  const auto [first, last] = summary.time_span();
  if (first != 0) {
    out << "time:     " << FormatIsoUtc(first) << " .. " << FormatIsoUtc(last) << " ("
        << FormatFixed(TicksToSeconds(last - first), 3) << " s)\n";
  }
  Counts(out, "entries by class", summary.entry_classes());
  Counts(out, "observations by class", summary.observation_classes());
  Counts(out, "actions by class", summary.action_classes());
  const auto sensors = summary.sensors();
  if (!sensors.empty()) {
    out << "sensors:\n";
    char line[512];
    std::snprintf(line, sizeof(line), "  %-16s %-30s %8s %11s %9s  %s\n", "label", "class",
                  "count", "span_s", "rate_hz", "sizes");
    out << line;
    for (const io::SensorStats& s : sensors) {
      std::snprintf(line, sizeof(line), "  %-16s %-30s %8llu %11s %9s  %s\n",
                    s.label.empty() ? "(none)" : s.label.c_str(), s.class_name.c_str(),
                    static_cast<unsigned long long>(s.count), FormatFixed(s.span_s(), 3).c_str(),
                    FormatFixed(s.rate_hz(), 3).c_str(), Sizes(s).c_str());
      out << line;
    }
  }
  return out.str();
}

}  // namespace evermap::app
