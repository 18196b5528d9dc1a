#pragma once
// A one-line progress bar on stderr for long runs. Quiet when stderr is not a terminal (CI, pipes), so
// logs stay clean.
#include <chrono>

namespace mvp {

class ProgressBar {
 public:
  // `enabled` is the caller's wish; the bar still stays silent unless stderr is a TTY.
  ProgressBar(bool enabled, double sequence_duration_s);
  ~ProgressBar();
  void update(double fraction);
  void done();

 private:
  bool active_;
  double duration_s_;
  int last_permille_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace mvp
