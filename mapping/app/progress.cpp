#include "mapping/app/progress.hpp"

#include <algorithm>
#include <cmath>

namespace orchard::mapping::app {

ProgressBar::ProgressBar(bool enabled, std::FILE* out, double line_period_s)
    : enabled_(enabled),
      out_(out),
      line_period_s_(line_period_s),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

std::string ProgressBar::render(double fraction, long frames, double elapsed_s,
                                const std::string& note) {
  fraction = std::clamp(fraction, 0.0, 1.0);
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(std::lround(fraction * kWidth));
  std::string bar = "[" + std::string(static_cast<std::size_t>(filled), '#') +
                    std::string(static_cast<std::size_t>(kWidth - filled), '.') + "]";
  const double fps = elapsed_s > 0 ? static_cast<double>(frames) / elapsed_s : 0.0;
  char eta[32] = "--:--";
  if (fraction > 1e-6 && fraction < 1.0) {
    const long s = std::lround(elapsed_s * (1.0 - fraction) / fraction);
    std::snprintf(eta, sizeof eta, "%02ld:%02ld", s / 60, s % 60);
  } else if (fraction >= 1.0) {
    std::snprintf(eta, sizeof eta, "00:00");
  }
  char text[160];
  std::snprintf(text, sizeof text, "%s %5.1f%% %ld frames %.1f frames/s ETA %s", bar.c_str(),
                fraction * 100.0, frames, fps, eta);
  return note.empty() ? std::string(text) : std::string(text) + " " + note;
}

void ProgressBar::update(double fraction, long frames, const std::string& note) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const bool lines = line_period_s_ > 0.0;
  const auto period = lines ? std::chrono::duration<double>(line_period_s_)
                            : std::chrono::duration<double>(0.2);
  if (now - last_draw_ < period) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (lines) {
    std::fprintf(out_, "progress: %s\n", render(fraction, frames, elapsed, note).c_str());
  } else {
    std::fprintf(out_, "\r%s\x1b[K", render(fraction, frames, elapsed, note).c_str());
  }
  std::fflush(out_);
}

void ProgressBar::finish(long frames) {
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (line_period_s_ > 0.0) {
    std::fprintf(out_, "progress: %s\n", render(1.0, frames, elapsed, "").c_str());
  } else {
    std::fprintf(out_, "\r%s\x1b[K\n", render(1.0, frames, elapsed, "").c_str());
  }
  std::fflush(out_);
}

}  // namespace orchard::mapping::app
