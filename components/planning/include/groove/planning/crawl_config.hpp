#pragma once
// The crawl planner's parameters (deploy/config/planner.yaml, loaded by apps/groove-planner), one
// struct read by every part of the planner: the mode machine, the gait sequencer and the foothold
// model each take the fields they need. Plain data with defaults; validate() is the configure-time
// check (it throws, naming the field and its value), so nothing on the per-tick path re-checks them.

#include <cstdint>

namespace groove::planning {

enum class ContactSource : std::uint8_t {
  kProbability = 0,  // BaseState::contact_probability ≥ contact_probability_threshold
  kJointTorque = 1,  // estimated force along the target normal ≥ contact_force_threshold_N
};

struct CrawlConfig {
  double rate_hz = 1000.0;                 // step() calls per second (> 0)
  // Gait
  double max_step_length_m = 0.25;         // bound on |step| per cycle (> 0)
  double max_yaw_rate_rad_s = 0.2;         // bound on |yaw rate| (≥ 0)
  double step_height_m = 0.10;             // swing clearance along the normal (> 0)
  double swing_duration_s = 1.0;           // (> 0)
  double shift_duration_s = 1.0;           // CoM shift before each swing (> 0)
  double stability_margin_m = 0.12;        // CoM projection to every support-triangle edge (≥ 0)
  double foot_offset_x_m = 0.3674;         // nominal foothold, gait frame: (±x, ±y) (> 0)
  double foot_offset_y_m = 0.3233;         //   HyQ's standing pose, FACTS.md §5.1
  // Height: CoM above the mean foot-centre height, along gravity. 0 keeps the height the robot
  // has when the stand-up starts. 0.528 = HyQ's standing pose (FACTS.md §5.1: CoM 0.5496 m above
  // the ground with the 0.02175 m foot spheres touching it).
  double com_height_m = 0.528;
  double sit_com_height_m = 0.30;          // where sit-down ends, or as low as the legs reach (> 0, < standing height)
  double stand_up_duration_s = 2.0;        // (> 0)
  double sit_down_duration_s = 2.0;        // (> 0)
  bool follow_slope = false;               // false: trunk level (the paper); true: parallel to the
                                           // plane of the four footholds
  // Touch-down
  ContactSource contact_source = ContactSource::kProbability;
  double contact_probability_threshold = 0.5;  // (0, 1]
  double contact_force_threshold_N = 20.0;     // (> 0)
  double early_contact_fraction = 0.5;         // contacts before this fraction of the swing are ignored, [0, 1)
  double search_depth_m = 0.08;                // (≥ 0)
  double search_speed_m_s = 0.15;              // peak speed of the search (> 0)
  // Force handover
  double unload_duration_s = 0.25;             // before a lift-off, within the shift [0, shift_duration_s]
  double load_duration_s = 0.25;               // after a touch-down (≥ 0)
  // Safe stop while crawling (see Faults above)
  double max_orientation_error_rad = 0.035;    // (> 0)
  double max_slip_duration_s = 0.15;           // (> 0)
  double landing_duration_s = 0.25;            // the swing foot's way down on such a halt (> 0)
  // Terrain
  double mu = 0.5;                         // the controller's friction coefficient, (0, 2]
  int plane_window = 10;                   // footholds per side in the plane estimate, [3, 16]
  double plane_min_spread_m = 0.005;       // spread below which footholds do not span a direction (> 0)
  double lateral_probe_m = 0.05;           // foothold offset up/down a side's plane when estimating (≥ 0)
  double plane_sample_spacing_m = 0.01;    // a stance foot that moved this far adds a sample (> 0)
  double plane_sample_settle_s = 0.01;     // stand-up: the loaded feet start the planes after this [0, stand-up)
  double prior_force_threshold_N = 50.0;   // a side's force direction is a prior above this (> 0)
  // Scenario
  double stop_after_distance_m = 0.0;      // stop once the CoM is this far from the crawl's start (0: never)
};

// Throws std::invalid_argument naming the first field out of its range, and the value.
void validate(const CrawlConfig& config);

}  // namespace groove::planning
