// Runs a libFuzzer target (its LLVMFuzzerTestOneInput, linked in) without
// libFuzzer: the CI form of fuzzing (fuzz/CMakeLists.txt registers one ctest
// per target, label "fuzz"). Deterministic: the same inputs on every run.
//
//   fuzz_seeded_<target> --name NAME --seeds DIR [--replay DIR]...
//                        --mutations N [--max-len BYTES] [--write-inputs DIR]
//
// 1. every file of --seeds (sorted by name; at least one is required),
// 2. every file of each --replay directory that exists, subfolders included
//    (regression inputs),
// 3. N mutants of every seed (seeded_mutation.h; generator seed from NAME).
// --write-inputs also writes every input run to DIR (input-<k>), e.g. to
// measure the coverage of the CI run with a libFuzzer build (-runs=0 DIR).
// Nothing is caught here: an exception the target lets escape terminates the
// program, and a sanitizer report or a trap kills it, so ctest fails. On
// such a failure the input at fault is written to
// `fuzz-failure-NAME.bin` in the working directory (the build directory)
// and its path printed, so that it can be replayed, minimised and added to
// tests/fuzz-regressions/NAME/.
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "seeded_mutation.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

namespace fs = std::filesystem;

// What is running, for the failure hooks (which may run in a signal handler:
// plain globals, no allocation there).
const std::vector<uint8_t>* g_current = nullptr;
char g_failure_path[512] = "";
char g_current_label[600] = "";  // which input: a file, or mutant k of a seed
pid_t g_pid = 0;

void SaveCurrentInput() {
  // Forked children (the rawlog target's decoder) crash on purpose.
  if (g_current == nullptr || ::getpid() != g_pid) return;
  const int fd = ::open(g_failure_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;
  const uint8_t* p = g_current->data();
  size_t left = g_current->size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n <= 0) break;
    p += n;
    left -= static_cast<size_t>(n);
  }
  ::close(fd);
  const char prefix[] = "\nfuzz: failing input (";
  (void)!::write(2, prefix, sizeof prefix - 1);
  (void)!::write(2, g_current_label, std::strlen(g_current_label));
  const char middle[] = ") written to ";
  (void)!::write(2, middle, sizeof middle - 1);
  (void)!::write(2, g_failure_path, std::strlen(g_failure_path));
  (void)!::write(2, "\n", 1);
  g_current = nullptr;
}

void OnFatalSignal(int sig) {
  SaveCurrentInput();
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

#if defined(__SANITIZE_ADDRESS__)
#define EVERMAP_FUZZ_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EVERMAP_FUZZ_SANITIZED 1
#endif
#endif

#ifdef EVERMAP_FUZZ_SANITIZED
extern "C" void __sanitizer_set_death_callback(void (*callback)(void));
#endif

void InstallFailureHooks(const std::string& name) {
  g_pid = ::getpid();
  std::snprintf(g_failure_path, sizeof g_failure_path, "%s/fuzz-failure-%s.bin",
                fs::current_path().c_str(), name.c_str());
  std::set_terminate([] {
    SaveCurrentInput();
    // Print what escaped, then abort as the default handler would.
    if (const std::exception_ptr e = std::current_exception()) {
      try {
        std::rethrow_exception(e);
      } catch (const std::exception& x) {
        std::fprintf(stderr, "fuzz: uncaught exception: %s\n", x.what());
      } catch (...) {
        std::fprintf(stderr, "fuzz: uncaught exception of unknown type\n");
      }
    }
    std::abort();
  });
#ifdef EVERMAP_FUZZ_SANITIZED
  // ASan handles SEGV, BUS and FPE itself and calls this before dying; traps
  // (SIGILL) and aborts are left to us.
  __sanitizer_set_death_callback(SaveCurrentInput);
  for (const int sig : {SIGILL, SIGABRT}) ::signal(sig, OnFatalSignal);
#else
  for (const int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::signal(sig, OnFatalSignal);
#endif
}

[[noreturn]] void Usage(const char* message) {
  std::fprintf(stderr,
               "%s\nusage: fuzz_seeded_<target> --name NAME --seeds DIR [--replay DIR]... "
               "--mutations N [--max-len BYTES] [--write-inputs DIR]\n",
               message);
  std::exit(2);
}

std::vector<fs::path> FilesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().filename() != "README.md") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<uint8_t> ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "fuzz: cannot read %s\n", path.c_str());
    std::exit(2);
  }
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path g_write_dir;  // --write-inputs
uint64_t g_inputs_run = 0;

void Run(const std::vector<uint8_t>& input) {
  if (!g_write_dir.empty()) {
    std::ofstream(g_write_dir / ("input-" + std::to_string(g_inputs_run)), std::ios::binary)
        .write(reinterpret_cast<const char*>(input.data()), static_cast<std::streamsize>(input.size()));
  }
  ++g_inputs_run;
  g_current = &input;
  LLVMFuzzerTestOneInput(input.data(), input.size());
  g_current = nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  std::string name;
  fs::path seeds_dir;
  std::vector<fs::path> replay_dirs;
  long long mutations = -1;
  long long max_len = 1 << 16;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) Usage(("missing value of " + arg).c_str());
    const char* value = argv[++i];
    if (arg == "--name") {
      name = value;
    } else if (arg == "--seeds") {
      seeds_dir = value;
    } else if (arg == "--replay") {
      replay_dirs.emplace_back(value);
    } else if (arg == "--mutations") {
      mutations = std::atoll(value);
    } else if (arg == "--max-len") {
      max_len = std::atoll(value);
    } else if (arg == "--write-inputs") {
      g_write_dir = value;
      fs::create_directories(g_write_dir);
    } else {
      Usage(("unknown option " + arg).c_str());
    }
  }
  if (name.empty() || seeds_dir.empty() || mutations < 0 || max_len <= 0) Usage("missing or invalid options");
  if (!fs::is_directory(seeds_dir)) Usage(("no seed directory " + seeds_dir.string()).c_str());
  InstallFailureHooks(name);
  const auto start = std::chrono::steady_clock::now();

  std::vector<std::vector<uint8_t>> seeds;
  std::vector<fs::path> seed_files = FilesIn(seeds_dir);
  for (const fs::path& f : seed_files) seeds.push_back(ReadAll(f));
  if (seeds.empty()) Usage(("no seeds in " + seeds_dir.string()).c_str());
  for (size_t s = 0; s < seeds.size(); ++s) {
    std::snprintf(g_current_label, sizeof g_current_label, "seed %s", seed_files[s].c_str());
    Run(seeds[s]);
  }

  size_t replayed = 0;
  for (const fs::path& dir : replay_dirs) {
    if (!fs::is_directory(dir)) continue;
    for (const fs::path& f : FilesIn(dir)) {
      std::snprintf(g_current_label, sizeof g_current_label, "regression input %s", f.c_str());
      Run(ReadAll(f));
      ++replayed;
    }
  }

  const evermap::fuzz::Mutator mutator(evermap::fuzz::NameSeed(name), seeds, static_cast<size_t>(max_len));
  for (size_t s = 0; s < seeds.size(); ++s) {
    for (long long step = 0; step < mutations; ++step) {
      std::snprintf(g_current_label, sizeof g_current_label, "mutant %lld of seed %s", step,
                    seed_files[s].c_str());
      Run(mutator.Mutate(s, static_cast<uint64_t>(step)));
    }
  }

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("fuzz %s: %zu seeds, %zu regression inputs, %lld mutants per seed (%llu inputs) in %.2f s\n",
              name.c_str(), seeds.size(), replayed, mutations, static_cast<unsigned long long>(g_inputs_run),
              seconds);
  return 0;
}
