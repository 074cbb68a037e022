#pragma once
/// Progress of a long run: fraction, frames per second, ETA. On a terminal, a one-line bar
/// redrawn in place; on anything else (the mission's log files, a systemd journal), a plain line
/// every `line_period_s`, so a 30-minute SLAM run in a log is never silent.

#include <chrono>
#include <cstdio>
#include <string>

namespace orchard::mapping::app {

class ProgressBar {
 public:
  /// `enabled` false prints nothing (--quiet). `line_period_s` 0: the terminal bar; > 0: a
  /// plain line (no carriage return, no escape codes) at most this often.
  explicit ProgressBar(bool enabled, std::FILE* out = stderr, double line_period_s = 0.0);
  /// Redraws at most every 0.2 s: `fraction` of the input done, `frames` processed so far.
  void update(double fraction, long frames, const std::string& note = "");
  /// Final line with a newline.
  void finish(long frames);
  /// The text of the bar for given values (tests).
  static std::string render(double fraction, long frames, double elapsed_s,
                            const std::string& note);

 private:
  bool enabled_;
  std::FILE* out_;
  double line_period_s_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace orchard::mapping::app
