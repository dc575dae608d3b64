// Text and JSON forms of a rawlog scan, for `evermap rawlog info`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "evermap/io/rawlog_scan.h"
#include "evermap/io/rawlog_summary.h"

namespace evermap::app {

nlohmann::json RawlogReportJson(const std::string& path, const io::ScanOutcome& outcome,
                                const io::RawlogSummary& summary);
std::string RawlogReportText(const std::string& path, const io::ScanOutcome& outcome,
                             const io::RawlogSummary& summary);

}  // namespace evermap::app
