// Soak test (issue 18, item 6): a simulated year of daily map updates on a
// 10-node map (bench/soak/soak_map.h) and of spectral-octree growth
// (bench/soak/soak_octree.h), with the process memory, file sizes and model
// counts reported at every month end. Built by CI with the benchmarks, run
// on demand (it is not a ctest):
//
//   build/bench/bench_soak [--days N] [--out DIR] [--csv PATH] [--seed S]
//                          [--part map|octree|both] [--jobs 1|2] [--every D]
//
// Defaults: 365 days, --out /tmp/evermap-soak (bundle, .evtm), --csv
// <out>/soak.csv, seed 2027, both parts, run in parallel as two child
// processes (each part's RSS is its own process's); rows at every month end
// of the simulated 2027, or every D days with --every. Prints one table per
// part, then the slope per day of RAM and of every file size over months
// 2..12 with its classification (soak/soak_report.h). Exit status: 0 when
// nothing grows linearly, 3 when some series does, 2 for bad arguments, 1
// for an error.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "soak/soak_map.h"
#include "soak/soak_octree.h"
#include "soak/soak_report.h"

namespace {

using namespace evermap::soak;
namespace fs = std::filesystem;

struct Args {
  int days = 365;
  std::string out = "/tmp/evermap-soak";
  std::string csv;
  uint64_t seed = 2027;
  std::string part = "both";
  int jobs = 2;
  int every = 0;
};

[[noreturn]] void Usage(const std::string& message, int status = 2) {
  (status == 0 ? std::cout : std::cerr) << "bench_soak: " << message
            << "\nusage: bench_soak [--days N (1..3650)] [--out DIR] [--csv PATH] [--seed S]"
               " [--part map|octree|both] [--jobs 1|2] [--every D]\n";
  std::exit(status);
}

long ParseInt(const std::string& flag, const std::string& text, long lo, long hi) {
  size_t used = 0;
  long v = 0;
  try {
    v = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || v < lo || v > hi) {
    Usage(flag + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
          "], not '" + text + "'");
  }
  return v;
}

bool Inside(const fs::path& path, const fs::path& dir) {
  const fs::path p = fs::weakly_canonical(path), d = fs::weakly_canonical(dir);
  auto [a, b] = std::mismatch(d.begin(), d.end(), p.begin(), p.end());
  return a == d.end();
}

Args Parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") Usage("a simulated year of map updates and octree growth", 0);
    if (i + 1 >= argc) Usage(flag + " needs a value");
    const std::string value = argv[++i];
    if (flag == "--days") a.days = static_cast<int>(ParseInt(flag, value, 1, 3650));
    else if (flag == "--out") a.out = value;
    else if (flag == "--csv") a.csv = value;
    else if (flag == "--seed") a.seed = static_cast<uint64_t>(ParseInt(flag, value, 0, 1L << 62));
    else if (flag == "--every") a.every = static_cast<int>(ParseInt(flag, value, 1, 3650));
    else if (flag == "--jobs") a.jobs = static_cast<int>(ParseInt(flag, value, 1, 2));
    else if (flag == "--part") {
      if (value != "map" && value != "octree" && value != "both") Usage("--part must be map, octree or both");
      a.part = value;
    } else {
      Usage("unknown option " + flag);
    }
  }
  if (a.csv.empty()) a.csv = (fs::path(a.out) / "soak.csv").string();
  for (const std::string& p : {a.out, a.csv}) {
    if (Inside(p, EVERMAP_SOURCE_DIR)) Usage(p + " is inside the source tree " EVERMAP_SOURCE_DIR);
  }
  return a;
}

// A part run in a child process; its rows come back through a pipe.
struct Child {
  std::string part;
  pid_t pid = -1;
  int fd = -1;
};

void RunPart(const std::string& part, const Args& a, int fd) {
  auto emit = [&](const Row& r) {
    const std::string line = EncodeRow(r) + "\n";
    if (::write(fd, line.data(), line.size()) != static_cast<ssize_t>(line.size())) std::_Exit(1);
    std::cerr << "soak " << part << ": day " << r.day << " done\n";
  };
  const fs::path dir = fs::path(a.out) / part;
  fs::create_directories(dir);
  if (part == "map") {
    RunMapSoak({.days = a.days, .nodes = 10, .seed = a.seed, .every = a.every, .dir = dir.string(),
                .map_ini = EVERMAP_SOURCE_DIR "/ini/map.ini"},
               emit);
  } else {
    RunOctreeSoak({.days = a.days, .seed = a.seed, .every = a.every, .dir = dir.string(),
                   .temporal_ini = EVERMAP_SOURCE_DIR "/ini/temporal.ini"},
                  emit);
  }
}

Child Start(const std::string& part, const Args& a) {
  int p[2];
  if (::pipe(p) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::close(p[0]);
    int status = 0;
    try {
      RunPart(part, a, p[1]);
    } catch (const std::exception& e) {
      std::cerr << "bench_soak " << part << ": " << e.what() << "\n";
      status = 1;
    }
    ::close(p[1]);
    std::cerr.flush();
    std::_Exit(status);
  }
  ::close(p[1]);
  return {part, pid, p[0]};
}

std::vector<Row> Finish(Child& c) {
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = ::read(c.fd, buf, sizeof buf)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("read from " + c.part + " child failed");
    }
    text.append(buf, static_cast<size_t>(n));
  }
  ::close(c.fd);
  int status = 0;
  ::waitpid(c.pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("the " + c.part + " part failed");
  std::vector<Row> rows;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) rows.push_back(DecodeRow(line));
  return rows;
}

struct Series {
  std::string name;
  double flat_fraction, flat_floor;
  std::string unit;
  double divisor;
};

// Prints the fits; true if one is linear.
bool PrintFits(const std::vector<Row>& rows, const std::vector<Series>& series) {
  bool linear = false;
  std::cout << "growth over rows 2.." << rows.size()
            << " (linear fit slope; classification: soak/soak_report.h)\n";
  for (const Series& s : series) {
    const GrowthFit g = FitGrowth(rows, s.name, s.flat_fraction, s.flat_floor);
    std::cout << "  " << std::left << std::setw(22) << s.name << std::right << std::fixed
              << std::setprecision(3) << std::setw(12) << g.slope_per_day / s.divisor << " " << s.unit
              << "/day  change " << std::setw(10) << g.change / s.divisor << " " << s.unit << " (mean "
              << std::setprecision(1) << g.mean / s.divisor << "), 2nd/1st half growth "
              << std::setprecision(2) << g.half_ratio << ", sse lin/log "
              << (g.sse_log > 0 ? g.sse_linear / g.sse_log : 0.0) << "  -> " << GrowthName(g.growth)
              << "\n";
    linear = linear || g.growth == Growth::kLinear;
  }
  std::cout.unsetf(std::ios::floatfield);
  return linear;
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = Parse(argc, argv);
  const auto start = std::chrono::steady_clock::now();
  try {
    fs::create_directories(a.out);
    std::vector<std::string> parts;
    if (a.part != "octree") parts.push_back("map");
    if (a.part != "map") parts.push_back("octree");
    std::vector<std::vector<Row>> results;
    if (a.jobs == 2) {
      std::vector<Child> children;
      for (const std::string& p : parts) children.push_back(Start(p, a));
      for (Child& c : children) results.push_back(Finish(c));
    } else {
      for (const std::string& p : parts) {
        Child c = Start(p, a);
        results.push_back(Finish(c));
      }
    }
    bool linear = false;
    std::vector<Row> all;
    for (size_t i = 0; i < parts.size(); ++i) {
      const std::vector<Row>& rows = results[i];
      std::cout << "\n== " << parts[i] << " (" << a.days << " days, seed " << a.seed << ") ==\n";
      if (parts[i] == "map") {
        PrintTable(std::cout, rows,
                   {{"rss_kib", "RSS MiB", 1024, 1},      {"hwm_kib", "HWM MiB", 1024, 1},
                    {"bundle_bytes", "bundle KiB", 1024, 1}, {"nodes_evmn_bytes", "nodes KiB", 1024, 1},
                    {"history_bytes", "hist KiB", 1024, 1},
                    {"map_evmm_bytes", "map.evmm B", 1, 0},  {"ltm_min", "LTM min", 1, 0},
                    {"ltm_max", "LTM max", 1, 0},           {"stm_min", "STM min", 1, 0},
                    {"stm_max", "STM max", 1, 0},           {"day_records", "dayrecs", 1, 0},
                    {"applied_days", "days", 1, 0},
                    {"office_features_created", "created", 1, 0}, {"stored_features", "stored", 1, 0},          {"nodes_updated_share", "upd %", 0.01, 0}});
        linear |= PrintFits(rows, {{"rss_kib", 0.05, 1024, "KiB", 1},
                                   {"hwm_kib", 0.05, 1024, "KiB", 1},
                                   {"bundle_bytes", 0.05, 1024, "B", 1},
                                   {"nodes_evmn_bytes", 0.05, 1024, "B", 1},
                                   {"bundle_no_history_bytes", 0.05, 1024, "B", 1},
                                   {"history_bytes", 0.05, 1024, "B", 1},
                                   {"map_evmm_bytes", 0.05, 64, "B", 1},
                                   {"ltm_total", 0.05, 10, "features", 1},
                                   {"stm_total", 0.05, 10, "features", 1}});
      } else {
        PrintTable(std::cout, rows,
                   {{"rss_kib", "RSS MiB", 1024, 1},       {"hwm_kib", "HWM MiB", 1024, 1},
                    {"evtm_bytes", "evtm KiB", 1024, 1},     {"cells", "cells", 1, 0},
                    {"dynamic_cells", "dynamic", 1, 0},      {"components", "comps", 1, 0},
                    {"octree_nodes", "oct nodes", 1, 0},     {"frames", "frames", 1, 0},
                    {"timeline_samples", "samples seen", 1, 0}, {"builder_bytes", "builder KiB", 1024, 0}});
        linear |= PrintFits(rows, {{"rss_kib", 0.05, 1024, "KiB", 1},
                                   {"hwm_kib", 0.05, 1024, "KiB", 1},
                                   {"evtm_bytes", 0.05, 1024, "B", 1},
                                   {"cells", 0.05, 10, "cells", 1},
                                   {"octree_nodes", 0.05, 10, "nodes", 1},
                                   {"builder_bytes", 0.05, 1024, "B", 1}});
      }
      all.insert(all.end(), rows.begin(), rows.end());
    }
    WriteCsv(a.csv, all);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "\ncsv: " << a.csv << "\nwall time: " << std::fixed << std::setprecision(1) << wall
              << " s (" << a.jobs << " job" << (a.jobs > 1 ? "s" : "") << ")\n";
    if (linear) std::cout << "RESULT: something grows linearly in days\n";
    return linear ? 3 : 0;
  } catch (const std::exception& e) {
    std::cerr << "bench_soak: " << e.what() << "\n";
    return 1;
  }
}
