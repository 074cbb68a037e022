#pragma once
/// A one-line progress bar on a terminal stream: fraction, frames per second, ETA.

#include <chrono>
#include <cstdio>
#include <string>

namespace orchard::mapping::app {

class ProgressBar {
 public:
  /// `enabled` false prints nothing (e.g. --quiet or not a terminal).
  explicit ProgressBar(bool enabled, std::FILE* out = stderr);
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
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace orchard::mapping::app
