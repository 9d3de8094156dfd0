#pragma once
// Checks that the bridge ticks at the rate this process was configured for. Every ticked process
// turns ticks into time with the HAL rate of its parameter file (the key bridge.rate_hz, the same
// key as the bridge's, so one `groove-launch --set bridge.rate_hz=HZ` reaches them all). A process
// left at another rate than the bridge's runs on a wrong dt without noticing (an estimator at
// 1 kHz behind an 800 Hz bridge drifts 18 %), so each one feeds this check the header of every
// hal/state it takes and stops when it reports kMismatch.
//
// The bridge's periods are measured from the samples themselves: the stamp advance between two
// consecutive samples over their tick difference (a lost sample spans several ticks). In lockstep
// stamp_ns = tick × period_ns exactly, and every statistic below is the bridge's rate. In real
// time stamp_ns is the wall time of the reading: wake-up jitter moves single periods both ways,
// and an overrun lengthens one (the bridge then re-anchors its deadlines: never a burst of short
// periods to catch up), so overload looks like a slower bridge and must not be taken for one. A
// window of periods is therefore judged with two figures, each blind to the overruns:
//   faster  the window's mean rate (its ticks over its span) is above the configured rate: the
//           jitter of consecutive periods cancels in the span, and overruns only lower it;
//   slower  even its shortest period is longer than the configured one: one on-time tick in the
//           window is enough to clear an overloaded bridge, and jitter only shortens it (so in
//           real time a slower bridge is caught when its wake-up jitter is below the difference
//           of the periods: 250 us for 800 Hz against 1 kHz; lockstep is exact).
// Either one by more than the tolerance, in two windows in a row (one start-up stall of a real-
// time chain is not a verdict), is a mismatch; a window within both is consistent. A bridge none
// of whose ticks came on time in two windows does not hold its rate and reads as a mismatch too.
// A full window is judged and a new one starts, so a bridge restarted at another rate is caught
// as well. measured_rate_hz() is the median period's rate: the bridge's, in lockstep and on time.
//
// A tick that does not advance (a restarted bridge's tick 0, a reordered sample) starts a new time
// base: no period is taken across it. Free of DDS; no allocation in observe().

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "groove/runtime/parameters.hpp"

namespace groove::runtime {

// The HAL rate's key in every process's parameter file: the bridge's own key.
inline constexpr std::string_view kHalRateKey = "bridge.rate_hz";

// The HAL rate (Hz) of a parameter file, in the range the bridge accepts.
double load_hal_rate_hz(const Parameters& parameters);

enum class HalRateStatus {
  kMeasuring,   // no window judged yet
  kConsistent,  // the last window's rate is the configured one (within the tolerance)
  kMismatch,    // the last two windows' rate is not: the process must not run on
};

class HalRateCheck {
 public:
  static constexpr std::size_t kMaxWindowPeriods = 1000;

  // configured_rate_hz > 0; 1 <= window_periods <= kMaxWindowPeriods; 0 < tolerance_fraction < 1.
  // Throws std::invalid_argument otherwise.
  explicit HalRateCheck(double configured_rate_hz, std::size_t window_periods = 100,
                        double tolerance_fraction = 0.02);

  // One hal/state header: its tick and stamp_ns (ns on the bridge clock). Returns status().
  HalRateStatus observe(std::uint64_t tick, std::int64_t stamp_ns);
  // Forgets every sample (a new bridge); the status goes back to kMeasuring.
  void reset();

  HalRateStatus status() const { return status_; }
  double configured_rate_hz() const { return configured_rate_hz_; }
  // The median period's rate of the last judged window; 0 before the first.
  double measured_rate_hz() const { return measured_rate_hz_; }
  // The error line a process logs before it stops: both rates and the key that sets them.
  // `config_source` names the process's parameter file. Allocates: call it on a mismatch only.
  std::string mismatch_message(std::string_view config_source) const;

 private:
  double configured_rate_hz_;
  std::size_t window_periods_;
  double tolerance_fraction_;
  std::array<double, kMaxWindowPeriods> periods_ns_{};  // per-tick periods of the current window
  std::size_t count_ = 0;
  std::uint64_t window_ticks_ = 0;
  std::int64_t window_span_ns_ = 0;
  bool previous_window_mismatched_ = false;
  std::optional<std::uint64_t> last_tick_;
  std::int64_t last_stamp_ns_ = 0;
  HalRateStatus status_ = HalRateStatus::kMeasuring;
  double measured_rate_hz_ = 0.0;
};

}  // namespace groove::runtime
