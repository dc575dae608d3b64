#include "soak_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace evermap::soak {

ProcessMemory ReadProcessMemory() {
  ProcessMemory m;
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string key;
    uint64_t kib = 0;
    s >> key >> kib;
    if (key == "VmRSS:") m.rss_kib = kib;
    if (key == "VmHWM:") m.hwm_kib = kib;
  }
  return m;
}

uint64_t DiskBytes(const std::string& path) {
  namespace fs = std::filesystem;
  if (fs::is_regular_file(path)) return fs::file_size(path);
  uint64_t total = 0;
  if (!fs::is_directory(path)) return 0;
  for (const auto& e : fs::recursive_directory_iterator(path)) {
    if (e.is_regular_file()) total += e.file_size();
  }
  return total;
}

double Row::Get(const std::string& name) const {
  for (const auto& [n, v] : values) {
    if (n == name) return v;
  }
  return 0.0;
}

std::string EncodeRow(const Row& row) {
  std::ostringstream s;
  s << std::setprecision(17) << row.part << ' ' << row.month << ' ' << row.day;
  for (const auto& [n, v] : row.values) s << ' ' << n << '=' << v;
  return s.str();
}

Row DecodeRow(const std::string& line) {
  std::istringstream s(line);
  Row r;
  if (!(s >> r.part >> r.month >> r.day)) throw std::runtime_error("soak: bad row '" + line + "'");
  std::string kv;
  while (s >> kv) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos) throw std::runtime_error("soak: bad value '" + kv + "'");
    r.values.emplace_back(kv.substr(0, eq), std::stod(kv.substr(eq + 1)));
  }
  return r;
}

const char* GrowthName(Growth g) {
  switch (g) {
    case Growth::kFlat: return "flat";
    case Growth::kLogarithmic: return "logarithmic";
    case Growth::kLinear: return "LINEAR";
    case Growth::kTooShort: return "too short";
  }
  return "?";
}

namespace {

// Least squares y = a + b x; returns {a, b, sse}.
struct LineFit {
  double a = 0, b = 0, sse = 0;
};
LineFit FitLine(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  LineFit f;
  const double den = n * sxx - sx * sx;
  f.b = den != 0 ? (n * sxy - sx * sy) / den : 0.0;
  f.a = (sy - f.b * sx) / n;
  for (size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - (f.a + f.b * x[i]);
    f.sse += r * r;
  }
  return f;
}

// Linear interpolation of (x, y) at x0 (x ascending).
double At(const std::vector<double>& x, const std::vector<double>& y, double x0) {
  for (size_t i = 1; i < x.size(); ++i) {
    if (x0 <= x[i]) {
      const double w = (x0 - x[i - 1]) / (x[i] - x[i - 1]);
      return y[i - 1] + w * (y[i] - y[i - 1]);
    }
  }
  return y.back();
}

}  // namespace

GrowthFit FitGrowth(const std::vector<Row>& rows, const std::string& name, double flat_fraction,
                    double flat_floor) {
  GrowthFit g;
  std::vector<double> x, y, lx;
  for (size_t i = 1; i < rows.size(); ++i) {
    x.push_back(rows[i].day);
    lx.push_back(std::log(static_cast<double>(rows[i].day)));
    y.push_back(rows[i].Get(name));
  }
  if (x.size() < 3) return g;
  const LineFit lin = FitLine(x, y);
  const LineFit lg = FitLine(lx, y);
  g.slope_per_day = lin.b;
  g.change = lin.b * (x.back() - x.front());
  for (double v : y) g.mean += v / static_cast<double>(y.size());
  g.sse_linear = lin.sse;
  g.sse_log = lg.sse;
  const double mid = 0.5 * (x.front() + x.back());
  const double first = At(x, y, mid) - y.front();
  const double second = y.back() - At(x, y, mid);
  g.half_ratio = first > 0 ? second / first : (second > 0 ? 1e9 : 0.0);
  if (std::abs(g.change) <= std::max(flat_fraction * std::abs(g.mean), flat_floor)) {
    g.growth = Growth::kFlat;
  } else if (g.change > 0 && g.sse_linear <= 1.25 * g.sse_log && g.half_ratio >= 0.7) {
    g.growth = Growth::kLinear;
  } else if (g.change > 0) {
    g.growth = Growth::kLogarithmic;
  } else {
    g.growth = Growth::kFlat;  // shrinking
  }
  return g;
}

void PrintTable(std::ostream& out, const std::vector<Row>& rows, const std::vector<Column>& cols) {
  std::vector<size_t> width;
  for (const Column& c : cols) width.push_back(std::max<size_t>(c.header.size(), 9));
  out << std::setw(5) << "month" << std::setw(5) << "day";
  for (size_t i = 0; i < cols.size(); ++i) out << "  " << std::setw(static_cast<int>(width[i])) << cols[i].header;
  out << '\n';
  for (const Row& r : rows) {
    out << std::setw(5) << r.month << std::setw(5) << r.day;
    for (size_t i = 0; i < cols.size(); ++i) {
      out << "  " << std::setw(static_cast<int>(width[i])) << std::fixed
          << std::setprecision(cols[i].decimals) << r.Get(cols[i].name) / cols[i].divisor;
    }
    out << '\n';
  }
  out.unsetf(std::ios::floatfield);
}

void WriteCsv(const std::string& path, const std::vector<Row>& rows) {
  std::vector<std::string> names;
  for (const Row& r : rows) {
    for (const auto& [n, v] : r.values) {
      if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
    }
  }
  std::ofstream out(path, std::ios::trunc);
  out << "part,month,day";
  for (const std::string& n : names) out << ',' << n;
  out << '\n' << std::setprecision(12);
  for (const Row& r : rows) {
    out << r.part << ',' << r.month << ',' << r.day;
    for (const std::string& n : names) {
      const auto it = std::find_if(r.values.begin(), r.values.end(),
                                   [&](const auto& p) { return p.first == n; });
      out << ',';
      if (it != r.values.end()) out << it->second;
    }
    out << '\n';
  }
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace evermap::soak
