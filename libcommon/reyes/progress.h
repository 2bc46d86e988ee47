// Render progress (render --progress): counts finished buckets and tells a callback how far the
// frame is, how long it has run and how long it may still take. The library never prints; the
// tool formats the state with progress_line() and writes it where it likes.
#pragma once

#include <chrono>
#include <functional>
#include <mutex>
#include <string>

namespace reyes {

struct ProgressState {
  int done = 0;           // buckets finished
  int total = 0;          // buckets in the frame
  double elapsed = 0;     // seconds since the frame's buckets started
  double remaining = -1;  // estimated seconds left (elapsed · (total − done) / done); −1: unknown
  bool final = false;     // the last report of the frame
};

using ProgressCallback = std::function<void(const ProgressState&)>;

// Reports to `callback` when made (0 done), after a finished bucket when at least `interval`
// seconds passed since the last report, and once with final = true: after the last bucket, or
// from finish() when that comes first (a frame without buckets). Thread-safe.
// A null callback makes every call a no-op.
class Progress {
 public:
  Progress(ProgressCallback callback, int total, double interval = 0.1);

  void bucket_done();
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  ProgressState state_locked(bool final) const;

  ProgressCallback callback_;
  int total_;
  double interval_;
  int done_ = 0;
  bool finished_ = false;
  Clock::time_point start_;
  Clock::time_point last_;
  std::mutex mutex_;
};

// One line of at most `width` columns (width ≥ 40 gives the whole line):
// "[########------------]  42%  1234/2940 buckets  3.2 s, ~4.4 s left". No newline, no escape
// sequences.
std::string progress_line(const ProgressState& state, int width);

}  // namespace reyes
