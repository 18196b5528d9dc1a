#include "core/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace mvp {

ProgressBar::ProgressBar(bool enabled, double sequence_duration_s)
    : active_(enabled && isatty(fileno(stderr))),
      duration_s_(sequence_duration_s),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() { done(); }

void ProgressBar::update(double fraction) {
  if (!active_) return;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int permille = static_cast<int>(fraction * 1000.0);
  if (permille == last_permille_) return;
  last_permille_ = permille;
  constexpr int kWidth = 40;
  const int filled = static_cast<int>(fraction * kWidth);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double speed = elapsed > 0.0 ? fraction * duration_s_ / elapsed : 0.0;
  std::fprintf(stderr, "\r[%.*s%*s] %5.1f%%  %.1f / %.1f s  (%.2fx real time)", filled,
               "########################################", kWidth - filled, "", fraction * 100.0,
               fraction * duration_s_, duration_s_, speed);
  std::fflush(stderr);
}

void ProgressBar::done() {
  if (!active_) return;
  std::fprintf(stderr, "\n");
  active_ = false;
}

}  // namespace mvp
