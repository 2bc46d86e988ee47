#include "reyes/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace reyes {

Progress::Progress(ProgressCallback callback, int total, double interval)
    : callback_(std::move(callback)),
      total_(std::max(0, total)),
      interval_(interval),
      start_(Clock::now()),
      last_(start_) {
  if (callback_) callback_(state_locked(false));
}

ProgressState Progress::state_locked(bool final) const {
  ProgressState s;
  s.done = done_;
  s.total = total_;
  s.elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  if (done_ > 0) s.remaining = s.elapsed * static_cast<double>(total_ - done_) / done_;
  s.final = final;
  return s;
}

void Progress::bucket_done() {
  if (!callback_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (done_ >= total_ && !finished_) {
    finished_ = true;
    callback_(state_locked(true));
    return;
  }
  const Clock::time_point now = Clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_) return;
  last_ = now;
  callback_(state_locked(false));
}

void Progress::finish() {
  if (!callback_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  callback_(state_locked(true));
}

std::string progress_line(const ProgressState& state, int width) {
  const int total = std::max(0, state.total);
  const int done = std::clamp(state.done, 0, total);
  const double fraction = total > 0 ? static_cast<double>(done) / total : 1.0;
  char tail[128];
  if (state.remaining >= 0 && !state.final) {
    std::snprintf(tail, sizeof tail, " %3d%%  %d/%d buckets  %.1f s, ~%.1f s left",
                  static_cast<int>(std::floor(fraction * 100)), done, total, state.elapsed,
                  state.remaining);
  } else {
    std::snprintf(tail, sizeof tail, " %3d%%  %d/%d buckets  %.1f s",
                  static_cast<int>(std::floor(fraction * 100)), done, total, state.elapsed);
  }
  const std::string text(tail);
  // The bar takes what the text leaves, between 10 and 40 cells.
  const int cells = std::clamp(width - static_cast<int>(text.size()) - 2, 10, 40);
  const int filled = static_cast<int>(std::floor(fraction * cells));
  std::string line = "[";
  line.append(static_cast<size_t>(filled), '#');
  line.append(static_cast<size_t>(cells - filled), '-');
  line += "]";
  line += text;
  if (width > 0 && static_cast<int>(line.size()) > width) line.resize(static_cast<size_t>(width));
  return line;
}

}  // namespace reyes
