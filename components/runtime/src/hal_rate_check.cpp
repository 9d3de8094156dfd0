#include "groove/runtime/hal_rate_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace groove::runtime {

double load_hal_rate_hz(const Parameters& parameters) { return parameters.get_double(kHalRateKey, {1.0, 20000.0}); }

HalRateCheck::HalRateCheck(double configured_rate_hz, std::size_t window_periods, double tolerance_fraction)
    : configured_rate_hz_(configured_rate_hz), window_periods_(window_periods), tolerance_fraction_(tolerance_fraction) {
  if (!(configured_rate_hz > 0.0 && std::isfinite(configured_rate_hz))) {
    throw std::invalid_argument("HalRateCheck: the configured rate must be > 0 Hz");
  }
  if (window_periods < 1 || window_periods > kMaxWindowPeriods) {
    throw std::invalid_argument("HalRateCheck: the window must hold 1 to " + std::to_string(kMaxWindowPeriods) +
                                " periods");
  }
  if (!(tolerance_fraction > 0.0 && tolerance_fraction < 1.0)) {
    throw std::invalid_argument("HalRateCheck: the tolerance must be in (0, 1)");
  }
}

HalRateStatus HalRateCheck::observe(std::uint64_t tick, std::int64_t stamp_ns) {
  if (last_tick_ && tick > *last_tick_ && stamp_ns > last_stamp_ns_) {
    const std::uint64_t ticks = tick - *last_tick_;
    const std::int64_t span_ns = stamp_ns - last_stamp_ns_;
    periods_ns_[count_++] = static_cast<double>(span_ns) / static_cast<double>(ticks);
    window_ticks_ += ticks;
    window_span_ns_ += span_ns;
  }
  last_tick_ = tick;
  last_stamp_ns_ = stamp_ns;
  if (count_ < window_periods_) return status_;

  const auto begin = periods_ns_.begin();
  const auto end = begin + static_cast<std::ptrdiff_t>(count_);
  const double shortest_rate_hz = 1e9 / *std::min_element(begin, end);
  const auto median = begin + static_cast<std::ptrdiff_t>(count_ / 2);
  std::nth_element(begin, median, end);
  measured_rate_hz_ = 1e9 / *median;
  const double mean_rate_hz = 1e9 * static_cast<double>(window_ticks_) / static_cast<double>(window_span_ns_);
  const bool faster = mean_rate_hz > (1.0 + tolerance_fraction_) * configured_rate_hz_;
  const bool slower = shortest_rate_hz < (1.0 - tolerance_fraction_) * configured_rate_hz_;
  const bool mismatched = faster || slower;
  if (!mismatched) {
    status_ = HalRateStatus::kConsistent;
  } else if (previous_window_mismatched_) {
    status_ = HalRateStatus::kMismatch;
  }
  previous_window_mismatched_ = mismatched;
  count_ = 0;
  window_ticks_ = 0;
  window_span_ns_ = 0;
  return status_;
}

void HalRateCheck::reset() {
  count_ = 0;
  window_ticks_ = 0;
  window_span_ns_ = 0;
  previous_window_mismatched_ = false;
  last_tick_.reset();
  last_stamp_ns_ = 0;
  status_ = HalRateStatus::kMeasuring;
  measured_rate_hz_ = 0.0;
}

std::string HalRateCheck::mismatch_message(std::string_view config_source) const {
  char text[512];
  std::snprintf(text, sizeof text,
                "the bridge ticks at %.1f Hz (hal/state stamps, two windows of %zu periods) but this process is configured "
                "for %.*s = %.1f Hz (%.*s): stopping. Give every process the bridge's rate with the one key, e.g. "
                "groove-launch FILE --set %.*s=%.0f (and no --rate on the bridge)",
                measured_rate_hz_, window_periods_, static_cast<int>(kHalRateKey.size()), kHalRateKey.data(),
                configured_rate_hz_, static_cast<int>(config_source.size()), config_source.data(),
                static_cast<int>(kHalRateKey.size()), kHalRateKey.data(), std::round(measured_rate_hz_));
  return text;
}

}  // namespace groove::runtime
