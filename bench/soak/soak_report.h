// The soak program's measurements (bench/soak_year.cpp): one row per
// simulated month, the process memory from /proc/self/status, the growth
// fits and their classification, and the table / CSV output.
//
// Classification of a series over the rows after the first (months 2..12 of
// a year; the first month is warm-up: caches, first allocations):
//   flat        the linear fit's change over the fitted span is below
//               `flat_fraction` of the mean value (or below `flat_floor`,
//               an absolute amount in the series' unit);
//   linear      otherwise, when the linear fit's residual is at most 1.25
//               times the log fit's (y = a + b ln day; the margin absorbs
//               allocator steps) AND the growth in the second half of the
//               span is at least 0.7 of the first half's (a linear series
//               gives 1.0, a log series over days 59..365 gives
//               ln(365/212) / ln(212/59) = 0.42);
//   logarithmic otherwise (growing, but slowing down).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace evermap::soak {

// VmRSS and VmHWM of this process, KiB (0 if /proc is unavailable).
struct ProcessMemory {
  uint64_t rss_kib = 0;
  uint64_t hwm_kib = 0;
};
ProcessMemory ReadProcessMemory();

// Bytes of every regular file under `path` (a file or a directory tree).
uint64_t DiskBytes(const std::string& path);

// One measurement of one part ("map" or "octree") at the end of a month.
struct Row {
  std::string part;
  int month = 0;  // 1-based
  int day = 0;    // simulated days done
  std::vector<std::pair<std::string, double>> values;  // column name, value

  double Get(const std::string& name) const;  // 0 if absent
};

// Rows as text lines, so a forked child can hand them to its parent:
//   part month day name=value name=value ...
std::string EncodeRow(const Row& row);
Row DecodeRow(const std::string& line);

enum class Growth { kFlat, kLogarithmic, kLinear, kTooShort };
const char* GrowthName(Growth g);

struct GrowthFit {
  double slope_per_day = 0.0;  // linear fit
  double change = 0.0;         // linear fit over the fitted span
  double mean = 0.0;
  double sse_linear = 0.0, sse_log = 0.0;
  double half_ratio = 0.0;  // growth of the second half / growth of the first
  Growth growth = Growth::kTooShort;
};

// Fits `name` over rows[1..] (see the header comment); kTooShort with fewer
// than 3 rows to fit.
GrowthFit FitGrowth(const std::vector<Row>& rows, const std::string& name, double flat_fraction,
                    double flat_floor);

// The table of the given columns (name, header, divisor for the unit).
struct Column {
  std::string name, header;
  double divisor = 1.0;
  int decimals = 0;
};
void PrintTable(std::ostream& out, const std::vector<Row>& rows, const std::vector<Column>& cols);

// Every row's columns (union over rows, in first-seen order) as CSV.
void WriteCsv(const std::string& path, const std::vector<Row>& rows);

}  // namespace evermap::soak
