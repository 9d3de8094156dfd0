#pragma once
// The motion generation block of Focchi et al. (Fig. 1): a quasi-static crawl that keeps the CoM
// inside the support triangle, swings one leg at a time, adapts its footholds to the terrain and
// hands the whole-body controller (components/control) each stance foot's contact normal and μ.
//
// @system CrawlPlanner (one step per HAL tick, rate_hz)
//   inputs   BaseState        base pose p_WB, q_WB (world); status (kNotConverged = not usable);
//                             contact_probability per foot (touch-down, ContactSource::kProbability)
//            HalState         joint positions (foot centres and CoM through the model) and measured
//                             torques (contact forces, ContactSource::kJointTorque)
//            OperatorCommand  through submit(): stand / crawl (forward and lateral speed or step
//                             length, yaw rate) / stop / sit down
//            terrain          optional, at configure(): a terrain description (components/terrain's Terrain)
//   output   PlannerReference every tick: mode, gait phase, CoM p/v/a, base R_d, ω_d, ω̇_d (world),
//                             stance flags, per-foot unit normal n_W and μ, per-foot position,
//                             velocity, acceleration (stance: the foothold at rest; swing: target)
//   state    mode, gait frame and cycle, footholds and their normals, the current CoM and
//            orientation segments, the swing trajectory, one terrain-plane estimate per side
//   params   CrawlConfig (deploy/config/planner.yaml)
// Everything in world coordinates; foot positions are foot-sphere centres (the controller tracks
// the foot frame origin). Time is tick / rate_hz.
//
// In parts, each with its own header and tests; CrawlPlanner is the facade that ties them together
// and owns the CoM/trunk motion (one minimum-jerk pose segment at a time) and the force handover:
//   mode_machine.hpp    ModeMachine: the modes below and their sub-states (one enum, ModeState),
//                       the command table, halts with their reasons and landings; StanceWatch
//                       (the safe stop), ScenarioDistance (the scenario's one stop)
//   gait_sequencer.hpp  GaitSequencer: the gait frame, the leg order, shift / swing / recentre
//                       (one enum, GaitPhase), lift-off, touch-down, the foot in the air
//   foothold_model.hpp  FootholdModel: footholds, normals, targets, the known terrain or the
//                       per-side plane estimates
//   crawl_config.hpp    CrawlConfig and its validation
//
// Mode machine (PlannerMode, groove/types/state.hpp). Commands set a goal; transitions happen at
// tick boundaries inside step():
//
//   kIdle     --stand|crawl, base state usable-->  kStandUp   (a pending crawl is remembered)
//   kStandUp  --height ramp done-->                kStand
//   kStand    --crawl-->                           kCrawl
//   kCrawl    --stop|stand, or scenario distance-> kStopping  (finish the step in progress)
//   kStopping --step done, CoM re-centred-->       kStand     (then kCrawl if crawl was commanded)
//   kStand    --sit down-->                        kSitDown
//   kSitDown  --height ramp done-->                kIdle      (the controller then damps)
//   any mode but kIdle --fault-->                  kHalted    (only reset() leaves it)
//
// submit() answers at once, per (command, mode); "·" = ignored (nothing to change):
//            kIdle     kStandUp   kStand    kCrawl    kStopping  kSitDown  kHalted
//   stand    accepted  ·          ·         accepted  ·          rejected  rejected
//   crawl    accepted  accepted   accepted  accepted  accepted   rejected  rejected
//   stop     ·         ·          ·         accepted  ·          ·         rejected
//   sit down ·         rejected   accepted  rejected  rejected   ·         rejected
// A stand or stop that cancels a pending crawl (commanded in kIdle, kStandUp or kStopping) is
// accepted too. A crawl command while crawling updates the speeds from the next cycle on; in
// kStopping it restarts the crawl once the robot stands. stop in kIdle forgets the goal.
// The scenario distance (stop_after_distance_m) stops the crawl once, like a stop command.
// Faults (HaltReason): the base state stops being usable, no touch-down within the search, a
// support triangle too small for the stability margin, or, while crawling, the stance no longer
// holds the robot: the base orientation is more than max_orientation_error_rad off its reference
// (the stance feet cannot produce the moment: walls steeper or friction lower than the gait needs
// on three feet), or the estimator has reported a sliding stance foot for max_slip_duration_s
// without a break. On those two a foot in the air does not stay there (three feet are what
// failed): it lands at once, straight down onto the terrain below it (landing_duration_s, then the
// usual search), and the robot holds on four feet. On every halt a foot that was being unloaded
// or loaded gets its full load back along the load ramp, never in one step.
//
// Crawl (one step per leg, order LH, LF, RH, RF, or LF, LH, RF, RH when the cycle's step goes
// backwards; one cycle = four steps):
//   1. shift: all four feet stance; the CoM moves (minimum-jerk, shift_duration_s) to the point of
//      the next support triangle (the other three feet) nearest to the gait's progression point
//      that keeps stability_margin_m from every edge; the base orientation moves to its next
//      target at the same time;
//   2. swing: the three feet stance, the CoM at rest at that point; the swing foot follows
//      SwingTrajectory from its foothold to its target (swing_duration_s, step_height_m);
//   3. touch-down: after early_contact_fraction of the swing, contact ends the swing where the foot
//      is; no contact by the end of the swing continues the search along −n up to search_depth_m
//      (at search_speed_m_s peak); none by then halts: the CoM stays where it is (inside the
//      other three feet's triangle with the margin), those three stay stance and the searching
//      foot holds its position in swing. It is not declared stance: the controller would load a
//      foot that touches nothing.
// The CoM is C² (every segment is minimum-jerk between rest states) and the stance set changes
// only while the CoM is at rest: exactly three feet during a swing, four during a shift.
// Targets: the gait frame G (x, y, yaw) advances by the commanded step (step_length_m, or
// forward/lateral speed × cycle time, clamped to max_step_length_m) and yaw (yaw_rate × cycle
// time) once per cycle; each foot steps to G_next ⊕ (±foot_offset_x_m, ±foot_offset_y_m), put on
// the terrain (see below), pulled back towards its old foothold (by quarters, down to stepping in
// place) if the leg cannot follow the whole swing within its joint limits from the base pose
// expected during the swing.
//
// Terrain normals and μ: with a terrain description, each foot gets the normal of the surface it
// stands on and targets lie on the terrain; without one, each side (left LF, LH; right RF, RH)
// keeps its own plane estimate from its footholds (plane_estimate.hpp), targets lie on that
// plane, and each target is moved alternately up and down the side's plane by lateral_probe_m so
// that the footholds span it; a stance foot that moves on the terrain (slides) by
// plane_sample_spacing_m adds its new position as a sample and becomes that foothold. μ is the
// controller's μ (CrawlConfig::mu), never the terrain's.
//
// Force handover (PlannerReference::load_fraction): a foot leaves the stance set only once the
// CoM has come to rest at least stability_margin_m inside the triangle of the other three, so the
// three-foot QP has slack and the desired wrench is the same before and after; a foot rejoins the
// stance set only when its contact is detected. So that its force does not jump at either switch
// (a 300 N step on a 50° wall makes the other feet slide for ~10 ms), the foot about to swing
// has load_fraction ramping 1 → 0 (minimum-jerk) over the last unload_duration_s of the shift,
// and a foot that touched down ramps 0 → 1 over load_duration_s; the controller moves its force
// off and on accordingly. Every other stance foot has 1. load_fraction is never below
// kMinLoadFraction, so a stance foot always has a usable value.

#include <array>
#include <cstdint>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "groove/model/joint_map.hpp"
#include "groove/model/model.hpp"
#include "groove/planning/crawl_config.hpp"
#include "groove/planning/foothold_model.hpp"
#include "groove/planning/gait_sequencer.hpp"
#include "groove/planning/mode_machine.hpp"
#include "groove/planning/plane_estimate.hpp"
#include "groove/planning/robot_kinematics.hpp"
#include "groove/planning/swing_trajectory.hpp"
#include "groove/planning/terrain_map.hpp"
#include "groove/terrain/terrain.hpp"
#include "groove/types/hal.hpp"
#include "groove/types/mode_names.hpp"
#include "groove/types/state.hpp"

namespace groove::planning {

enum class PlannerStatus : std::uint8_t {
  kOk = 0,
  kWaiting = 1,  // kIdle: no usable base state or no stand/crawl command yet
  kHalted = 2,   // see halt_reason()
};

// The smallest load_fraction a stance foot is given (at the first tick after a touch-down and
// the last before a lift-off).
inline constexpr double kMinLoadFraction = 0.01;

class CrawlPlanner {
 public:
  // The model must outlive the planner. Throws std::invalid_argument if the model and joint map
  // do not fit (see RobotKinematics).
  CrawlPlanner(const model::Model& model, const model::JointMapSpec& joint_map);

  // Validates and applies the config, takes a copy of the terrain description if one is given
  // (none: terrain planes are estimated), then reset(). Throws std::invalid_argument naming the
  // field and value.
  void configure(const CrawlConfig& config, const terrain::Terrain* terrain = nullptr);
  // Back to kIdle with no goal; forgets footholds, the gait and the plane estimates.
  void reset();
  // Like reset(), but keeps the terrain plane estimates: for a robot that stopped following the
  // plan (the HAL left active) on terrain that has not changed. A later stand-up keeps a side's
  // plane while the side's feet are within 2 cm of it (else the base state's frame has changed:
  // a restarted estimator) and adds them to it, instead of starting over from the contact forces.
  void abandon_plan();

  // A new operator command (see the table above). Allocation-free.
  CommandStatus submit(const OperatorCommand& command);

  // One tick. Fills `out` completely. Allocation-free, no exception.
  PlannerStatus step(const BaseState& base, const HalState& hal, std::uint64_t tick, PlannerReference& out);

  PlannerMode mode() const { return modes_.mode(); }
  HaltReason halt_reason() const { return modes_.halt_reason(); }
  const CrawlConfig& config() const { return config_; }
  bool has_terrain() const { return footholds_.has_terrain(); }
  // Plane estimate of the left (LF, LH) or right (RF, RH) side; meaningful without a terrain.
  const PlaneFit& side_plane(bool left) const { return footholds_.side_plane(left); }
  // Largest horizontal distance of the CoM reference from where the first crawl started [m]
  // (the sway of the crawl does not count).
  double distance_travelled() const { return distance_.distance_m(); }
  // Steps completed (touch-downs) since reset().
  std::uint64_t steps_completed() const { return gait_.steps_completed(); }
  const RobotKinematics& kinematics() const { return kinematics_; }

 private:
  // CoM position and base orientation between two rest states, minimum-jerk in time.
  struct PoseSegment {
    Eigen::Vector3d p0{Eigen::Vector3d::Zero()};
    Eigen::Vector3d p1{Eigen::Vector3d::Zero()};
    Eigen::Quaterniond q0{Eigen::Quaterniond::Identity()};
    Eigen::Quaterniond q1{Eigen::Quaterniond::Identity()};
    Eigen::Vector3d rotation_W{Eigen::Vector3d::Zero()};  // q1 = Exp(rotation_W) q0, world axes
    double t0 = 0.0;
    double duration = 1.0;
    double end() const { return t0 + duration; }
  };

  // Everything but the footholds and terrain planes back to its state after configure().
  void reset_plan();
  // Mode entries and the per-tick work of each mode (the transitions are the mode machine's).
  // From the measured robot; puts a foot the robot is not standing on down first.
  void start_stand_up(double t, const BaseState& base);
  // The stand-up's first part with `leg` in the air: it goes down its side's normal until contact.
  void start_putting_foot_down(double t, Leg leg);
  void advance_putting_foot_down(double t, const BaseState& base);
  void start_sit_down(double t);
  void start_crawl(double t);
  void start_step(double t);
  void start_recentre(double t);
  void advance_gait(double t, const BaseState& base);
  void touch_down(double t, const Eigen::Vector3d& p_WF);
  void halt(HaltReason reason, double t);
  // While crawling: halts when the stance no longer holds the robot (see Faults above).
  void watch_stance(double t, const BaseState& base);
  // Halted with the swing foot landing: contact makes it stance, the end of the search holds it.
  void advance_landing(double t, const BaseState& base);
  Eigen::Quaterniond trunk_target(double yaw) const;
  double stand_height() const;
  void begin_segment(double t, double duration, const Eigen::Vector3d& p1, const Eigen::Quaterniond& q1);
  void fill(double t, std::uint64_t tick, PlannerReference& out) const;

  RobotKinematics kinematics_;
  CrawlConfig config_;
  ModeMachine modes_;
  StanceWatch stance_watch_;
  ScenarioDistance distance_;
  GaitSequencer gait_;
  FootholdModel footholds_;

  // Motion and force handover
  PoseSegment segment_;
  double measured_height_m_ = 0.0;  // CoM above the mean foothold when the stand-up started
  double stand_up_t0_ = 0.0;        // [s]
  double halt_t_ = 0.0;             // [s]
  std::array<double, kNumLegs> halt_load_fraction_{};  // each foot's load_fraction at the halt
};

}  // namespace groove::planning
