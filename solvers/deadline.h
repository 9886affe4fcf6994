#pragma once
// When a solver must stop: a wall-clock deadline on the steady clock, and an external stop flag
// (set by the CLI's SIGINT handler) so that an interrupted run returns the best solution so far.
#include <atomic>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace uavcover {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  // No time limit, no stop flag.
  Deadline() : start_(Clock::now()), end_(Clock::time_point::max()) {}
  // time_limit_s <= 0 or infinity means no limit. `stop_flag` may be null.
  explicit Deadline(double time_limit_s, const std::atomic<bool>* stop_flag = nullptr)
      : start_(Clock::now()), end_(Clock::time_point::max()), stop_flag_(stop_flag) {
    if (time_limit_s > 0.0 && time_limit_s < 1e9) {
      end_ = start_ + std::chrono::duration_cast<Clock::duration>(
                          std::chrono::duration<double>(time_limit_s));
    }
  }

  bool has_limit() const { return end_ != Clock::time_point::max(); }
  bool stop_requested() const { return stop_flag_ != nullptr && stop_flag_->load(std::memory_order_relaxed); }
  // Without a limit the clock is not read: LP event handlers ask at every simplex iteration.
  bool expired() const { return stop_requested() || (has_limit() && Clock::now() >= end_); }
  double elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  // Seconds left; +infinity without a limit.
  double remaining_s() const {
    if (!has_limit()) return std::numeric_limits<double>::infinity();
    return std::chrono::duration<double>(end_ - Clock::now()).count();
  }
  const std::atomic<bool>* stop_flag() const { return stop_flag_; }

 private:
  Clock::time_point start_;
  Clock::time_point end_;
  const std::atomic<bool>* stop_flag_ = nullptr;
};

// A deadline for a step that may take `share` of the time `deadline` has left (no limit when it has
// none), with the same stop flag.
inline Deadline share_of_time_left(const Deadline& deadline, double share) {
  const double left = deadline.remaining_s();
  return Deadline(std::isfinite(left) ? std::max(1e-3, left * share) : 0.0, deadline.stop_flag());
}

}  // namespace uavcover
