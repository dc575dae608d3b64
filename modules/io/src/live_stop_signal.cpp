#include "evermap/io/live_stop_signal.h"

#include <signal.h>

#include <atomic>
#include <stdexcept>

namespace evermap::io {
namespace {

std::atomic<int> g_received{0};
std::atomic<bool> g_active{false};
struct sigaction g_previous_int {};
struct sigaction g_previous_term {};

void OnStopSignal(int signo) { g_received.store(signo); }

}  // namespace

LiveStopSignal::LiveStopSignal() {
  if (g_active.exchange(true)) throw std::logic_error("LiveStopSignal: one is already active");
  active_ = true;
  g_received.store(0);
  struct sigaction sa {};
  sa.sa_handler = OnStopSignal;
  sa.sa_flags = SA_RESTART;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, &g_previous_int);
  ::sigaction(SIGTERM, &sa, &g_previous_term);
}

LiveStopSignal::~LiveStopSignal() {
  if (!active_) return;
  ::sigaction(SIGINT, &g_previous_int, nullptr);
  ::sigaction(SIGTERM, &g_previous_term, nullptr);
  active_ = false;
  g_active.store(false);
}

int LiveStopSignal::received() { return g_received.load(); }

void LiveStopSignal::Finish() {
  const int signo = g_received.load();
  if (active_) {
    ::sigaction(SIGINT, &g_previous_int, nullptr);
    ::sigaction(SIGTERM, &g_previous_term, nullptr);
    active_ = false;
    g_active.store(false);
  }
  if (signo != 0) ::raise(signo);
}

}  // namespace evermap::io
