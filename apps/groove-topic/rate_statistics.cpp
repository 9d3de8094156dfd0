#include "rate_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace groove::topic {

RateStatistics::RateStatistics(std::size_t window) {
  if (window == 0) throw std::invalid_argument("the hz window must hold at least one period");
  periods_ns_.resize(window);
}

void RateStatistics::add(std::chrono::steady_clock::time_point arrival) {
  if (samples_++ > 0) {
    periods_ns_[next_] = std::chrono::duration_cast<std::chrono::nanoseconds>(arrival - last_).count();
    next_ = (next_ + 1) % periods_ns_.size();
    count_ = std::min(count_ + 1, periods_ns_.size());
  }
  last_ = arrival;
}

std::optional<RateStatistics::Summary> RateStatistics::summary() const {
  if (count_ == 0) return std::nullopt;
  double sum = 0.0;
  std::int64_t shortest = periods_ns_[0];
  std::int64_t longest = periods_ns_[0];
  for (std::size_t i = 0; i < count_; ++i) {
    sum += static_cast<double>(periods_ns_[i]);
    shortest = std::min(shortest, periods_ns_[i]);
    longest = std::max(longest, periods_ns_[i]);
  }
  const double mean = sum / static_cast<double>(count_);
  double squares = 0.0;
  for (std::size_t i = 0; i < count_; ++i) {
    const double d = static_cast<double>(periods_ns_[i]) - mean;
    squares += d * d;
  }
  return Summary{mean > 0.0 ? 1e9 / mean : 0.0, static_cast<double>(shortest) * 1e-9,
                 static_cast<double>(longest) * 1e-9, std::sqrt(squares / static_cast<double>(count_)) * 1e-9, count_};
}

}  // namespace groove::topic
