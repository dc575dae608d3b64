// SIGINT/SIGTERM as a request to stop live operation cleanly.
//
// core/signal_cleanup.h ends the process at once (removing temporary files,
// exit 130/143). A live run must first close its sensors and its recording,
// so while a LiveStopSignal exists the two signals only set a flag
// (async-signal-safe: one atomic store) that the live source polls. When the
// run is over, Finish() restores the previous handlers and, if a signal came,
// raises it again, so the process still ends the way core/signal_cleanup.h
// says (exit 130 or 143, temporary files removed). One at a time (a second
// LiveStopSignal while one exists is std::logic_error).
#pragma once

namespace evermap::io {

class LiveStopSignal {
 public:
  LiveStopSignal();
  ~LiveStopSignal();  // restores the handlers; never re-raises
  LiveStopSignal(const LiveStopSignal&) = delete;
  LiveStopSignal& operator=(const LiveStopSignal&) = delete;

  // The signal received (SIGINT or SIGTERM), 0 if none yet. Any thread.
  static int received();
  // Restores the previous handlers, then raises the received signal, if any
  // (with core's handlers installed this does not return).
  void Finish();

 private:
  bool active_ = false;
};

}  // namespace evermap::io
