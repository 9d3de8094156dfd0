#include "groove/planning/crawl_config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "groove/planning/plane_estimate.hpp"

namespace groove::planning {
namespace {

void require(bool ok, const char* field, double value, const char* what) {
  if (ok) return;
  std::ostringstream message;
  message << "CrawlConfig: " << field << " = " << value << " " << what;
  throw std::invalid_argument(message.str());
}

bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }
bool finite_non_negative(double x) { return std::isfinite(x) && x >= 0.0; }

}  // namespace

void validate(const CrawlConfig& c) {
  require(finite_positive(c.rate_hz), "rate_hz", c.rate_hz, "must be > 0");
  require(finite_positive(c.max_step_length_m), "max_step_length_m", c.max_step_length_m, "must be > 0");
  require(finite_non_negative(c.max_yaw_rate_rad_s), "max_yaw_rate_rad_s", c.max_yaw_rate_rad_s, "must be >= 0");
  require(finite_positive(c.step_height_m), "step_height_m", c.step_height_m, "must be > 0");
  require(finite_positive(c.swing_duration_s), "swing_duration_s", c.swing_duration_s, "must be > 0");
  require(finite_positive(c.shift_duration_s), "shift_duration_s", c.shift_duration_s, "must be > 0");
  require(finite_non_negative(c.stability_margin_m), "stability_margin_m", c.stability_margin_m, "must be >= 0");
  require(finite_positive(c.foot_offset_x_m), "foot_offset_x_m", c.foot_offset_x_m, "must be > 0");
  require(finite_positive(c.foot_offset_y_m), "foot_offset_y_m", c.foot_offset_y_m, "must be > 0");
  require(finite_non_negative(c.com_height_m), "com_height_m", c.com_height_m, "must be >= 0 (0: keep the height)");
  require(finite_positive(c.sit_com_height_m), "sit_com_height_m", c.sit_com_height_m, "must be > 0");
  require(c.com_height_m == 0.0 || c.sit_com_height_m < c.com_height_m, "sit_com_height_m", c.sit_com_height_m,
          "must be below com_height_m");
  require(finite_positive(c.stand_up_duration_s), "stand_up_duration_s", c.stand_up_duration_s, "must be > 0");
  require(finite_positive(c.sit_down_duration_s), "sit_down_duration_s", c.sit_down_duration_s, "must be > 0");
  require(c.contact_source == ContactSource::kProbability || c.contact_source == ContactSource::kJointTorque,
          "contact_source", static_cast<double>(c.contact_source), "is not a ContactSource");
  require(c.contact_probability_threshold > 0.0 && c.contact_probability_threshold <= 1.0,
          "contact_probability_threshold", c.contact_probability_threshold, "must be in (0, 1]");
  require(finite_positive(c.contact_force_threshold_N), "contact_force_threshold_N", c.contact_force_threshold_N,
          "must be > 0");
  require(c.early_contact_fraction >= 0.0 && c.early_contact_fraction < 1.0, "early_contact_fraction",
          c.early_contact_fraction, "must be in [0, 1)");
  require(finite_non_negative(c.search_depth_m), "search_depth_m", c.search_depth_m, "must be >= 0");
  require(finite_positive(c.search_speed_m_s), "search_speed_m_s", c.search_speed_m_s, "must be > 0");
  require(finite_non_negative(c.unload_duration_s) && c.unload_duration_s <= c.shift_duration_s, "unload_duration_s",
          c.unload_duration_s, "must be >= 0 and at most shift_duration_s");
  require(finite_non_negative(c.load_duration_s), "load_duration_s", c.load_duration_s, "must be >= 0");
  require(finite_positive(c.max_orientation_error_rad), "max_orientation_error_rad", c.max_orientation_error_rad,
          "must be > 0");
  require(finite_positive(c.max_slip_duration_s), "max_slip_duration_s", c.max_slip_duration_s, "must be > 0");
  require(finite_positive(c.landing_duration_s), "landing_duration_s", c.landing_duration_s, "must be > 0");
  require(c.mu > 0.0 && c.mu <= 2.0, "mu", c.mu, "must be in (0, 2]");
  require(c.plane_window >= 3 && c.plane_window <= SidePlaneEstimator::kMaxWindow, "plane_window", c.plane_window,
          "must be in [3, 16]");
  require(finite_positive(c.plane_min_spread_m), "plane_min_spread_m", c.plane_min_spread_m, "must be > 0");
  require(finite_non_negative(c.lateral_probe_m), "lateral_probe_m", c.lateral_probe_m, "must be >= 0");
  require(finite_non_negative(c.plane_sample_settle_s) && c.plane_sample_settle_s < c.stand_up_duration_s,
          "plane_sample_settle_s", c.plane_sample_settle_s, "must be >= 0 and shorter than stand_up_duration_s");
  require(finite_positive(c.plane_sample_spacing_m), "plane_sample_spacing_m", c.plane_sample_spacing_m,
          "must be > 0");
  require(finite_positive(c.prior_force_threshold_N), "prior_force_threshold_N", c.prior_force_threshold_N,
          "must be > 0");
  require(finite_non_negative(c.stop_after_distance_m), "stop_after_distance_m", c.stop_after_distance_m,
          "must be >= 0");
}

}  // namespace groove::planning
