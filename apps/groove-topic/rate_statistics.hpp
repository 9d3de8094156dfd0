#pragma once
// Arrival-rate statistics over the most recent periods, as `ros2 topic hz` prints them: mean rate,
// shortest and longest period and the standard deviation of the period. Free of DDS; the caller
// passes arrival times in.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace groove::topic {

class RateStatistics {
 public:
  // Keeps the last `window` periods (>= 1); the buffer is allocated here, add() does not allocate.
  explicit RateStatistics(std::size_t window);

  void add(std::chrono::steady_clock::time_point arrival);

  struct Summary {
    double rate_hz;        // 1 / mean period
    double min_period_s;
    double max_period_s;
    double stddev_period_s;  // population standard deviation
    std::size_t periods;   // periods in the window
  };
  // nullopt until two samples arrived.
  std::optional<Summary> summary() const;
  std::uint64_t samples() const { return samples_; }

 private:
  std::vector<std::int64_t> periods_ns_;  // ring buffer
  std::size_t next_ = 0;
  std::size_t count_ = 0;
  std::uint64_t samples_ = 0;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace groove::topic
