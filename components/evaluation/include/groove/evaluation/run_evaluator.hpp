#pragma once
// How a simulated run went, judged against the simulator's ground truth: the one definition of
// every figure the multi-process tests assert on and groove-report prints. It is fed the samples
// of a run in any interleaving (live from DDS, or from an MCAP recording) and pairs them by tick.
//
// Definitions (t counts from the first ground-truth sample; "judged" means t ≥ settle_s):
// - distance: horizontal CoM displacement from the first to the last ground-truth sample;
//   average speed = distance / the sim time the planner spent in crawl or stopping mode.
// - fell: the base tilted more than fall_tilt_deg from level, or the CoM dropped more than
//   fall_drop_m below the height the planner asked for (its latest reference paired with the
//   truth of the same tick; before any, the start height), so a planned sit-down is no fall
//   (sticky; the time it happened is kept).
// - stance-foot slip: a stance phase of a foot is a run of ground-truth ticks in contact. Its slip
//   is |∫ v_slip dt| over the phase, v_slip the simulator's tangential velocity of the contact
//   point: the net distance the contact point slid. (The foot centre is no slip measure: the foot
//   sphere rolls as the leg turns over it.) The path ∫ |v_slip| dt is reported beside it.
//   max_stance_slip_m counts only slip after settle_s (a phase that began earlier counts from then
//   on); max_stance_slip_from_touchdown_m is the same over whole phases from their touch-down, the
//   robot's first touch-down included. The last, unfinished phase of each foot counts too.
// - settle_slip_m: the start-up slide on its own: per foot |∫ v_slip dt| over its contact ticks
//   from its first touch-down until settle_s, the largest over the feet.
// - max_stance_drift_path_m: per foot ∫ |v_slip| dt over every tick in contact of the whole run
//   (back-and-forth creep adds up here where the net slip cancels), the largest over the feet.
// - GRFs inside the pyramids: a wbc/grf tick is inside when every stance foot's friction margin
//   is ≥ −1e-6 N (the controller's own pyramid, from its μ); the percentage is over judged ticks
//   whose QP was solved. The smallest margin is over the same ticks and feet. It holds by the
//   QP's construction; the cone figures below are the physical claim.
// - actual forces in the friction cones (the paper's Fig. 4, against ground truth): a loaded
//   contact is a foot in contact in sim/ground_truth whose true normal force f_n = f·n exceeds
//   loaded_force_N, n the true unit normal of the surface it presses on most. Its friction ratio
//   is |f − f_n n| / f_n. Over judged ticks whose planner reference (same tick) is not idle:
//   actual_grf.in_controller_cone_percent = share of loaded contacts with ratio ≤ μ_controller
//   (the μ the planner gives the controller for that foot, planner/reference of the same tick);
//   actual_grf.in_true_cone_percent = share with ratio ≤ μ_true (the surface's, ground truth);
//   actual_grf.max_friction_ratio = the largest ratio, with its foot and time. desired_grf: the
//   same three for the QP's forces (wbc/grf stance feet, desired f_n > loaded_force_N) in the cones
//   around the true normal of that foot's contact in the ground truth of the same tick (a foot
//   not in contact there has no true normal and is not counted).
// - force tracking (Fig. 3 as a number): per foot and world axis, RMS and largest |f_actual −
//   f_desired| over judged wbc/grf ticks k whose QP was solved, for the QP's stance feet; f_actual
//   is the ground truth of tick k+1, the first state the command of tick k acted on (a foot out of
//   contact there has f_actual = 0).
// - tracking: CoM error |p_WC − p_WC_ref| and orientation error angle(R_ref Rᵀ) over judged ticks
//   whose planner mode is not idle, reference and truth of the same tick; with an estimator, the
//   reference is in its frame, so the truth is moved by the estimate's error at convergence.
// - estimator (when estimator/state samples were given, from the first converged one): the
//   estimator's world frame is where it says the robot started, so positions are compared after
//   removing the position error of the first converged tick (as odometry is evaluated). Velocity
//   RMSE of the base linear velocity; largest base height error; largest roll/pitch error (the
//   angle between the estimated and the true gravity direction in the base frame); horizontal
//   drift = the horizontal position error at the end, also as a percentage of the distance.
// - feedback ratio: the share of joint torque that comes from feedback on the robot's state, over
//   judged ticks with wbc/command, hal/state and wbc/grf of the same tick:
//   Σ |τ_fb| / Σ (|τ_ff| + |τ_fb|) over joints and ticks, τ_fb = τ_joint + τ_swing, where
//   τ_joint = kp (q_des − q) + kd (qd_des − qd) is the command's joint impedance evaluated on the
//   hal/state it answers and τ_swing the swing legs' Cartesian impedance Jᵀ f_swing that the
//   controller folds into the feed-forward torque (wbc/grf feedback_torque); τ_ff = the command's
//   feed-forward torque less τ_swing (stance legs: gravity compensation − Jᵀ f of the QP; swing
//   legs: gravity compensation). Reported over all legs, per leg (the same sums over that leg's
//   joints), and by source (joint_ and swing_feedback_ratio: each source's Σ|τ| over the same
//   denominator, so the two add up to feedback_ratio).
// - QP solve time (wbc/grf) and hal/state → wbc/command latency (times given by the caller, the
//   same clock for both: groove-scenario gives the DDS source timestamps, when the bridge wrote
//   hal/state and the wbc wrote its answer; groove-report the recording's log times): median, 99th and 99.9th percentile; deadline misses = the
//   commands that came more than one HAL period (1 / rate_hz) after their hal/state, too late for
//   the next tick of a real-time bridge. Wall-clock figures: not reproducible between runs, unlike
//   everything else.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "groove/types/hal.hpp"
#include "groove/types/state.hpp"

namespace groove::evaluation {

struct EvaluationConfig {
  double rate_hz = 1000.0;      // HAL tick rate
  double settle_s = 1.0;        // figures are judged from this sim time on
  double fall_tilt_deg = 30.0;
  double fall_drop_m = 0.15;
  double loaded_force_N = 20.0;  // a contact is loaded above this normal force (cone figures)
};

struct Percentiles {
  std::uint64_t samples = 0;
  double median = 0.0;
  double p99 = 0.0;
  double p999 = 0.0;
  double max = 0.0;
};

// Friction-cone figures of one force source over the loaded contacts judged (definitions above).
struct ConeFigures {
  std::uint64_t contacts = 0;
  double in_controller_cone_percent = 0.0;
  double in_true_cone_percent = 0.0;
  double max_friction_ratio = 0.0;
  std::string max_friction_ratio_foot = "none";
  double max_friction_ratio_at_s = 0.0;
};

struct Summary {
  // Run
  std::uint64_t ticks = 0;               // ground-truth samples
  double sim_time_s = 0.0;
  double crawl_time_s = 0.0;
  double distance_m = 0.0;
  double average_speed_m_s = 0.0;
  std::uint64_t steps = 0;               // finished swing phases (touch-downs after a lift-off)
  bool fell = false;
  double fell_at_s = 0.0;
  bool finite = true;                    // no sample failed validation
  std::string final_planner_mode = "none";
  // Contacts
  std::uint64_t stance_phases = 0;
  double max_stance_slip_m = 0.0;
  double max_stance_slip_path_m = 0.0;
  std::string max_slip_foot = "none";
  double max_slip_at_s = 0.0;
  double max_stance_slip_from_touchdown_m = 0.0;
  double settle_slip_m = 0.0;
  std::string settle_slip_foot = "none";
  double max_stance_drift_path_m = 0.0;
  std::string max_drift_foot = "none";
  // Forces
  std::uint64_t grf_ticks = 0;
  double grf_inside_percent = 0.0;
  double min_friction_margin_N = 0.0;
  std::uint64_t qp_failures = 0;         // ticks with a QP status other than optimal
  ConeFigures actual_grf;                // ground-truth forces in the cones
  ConeFigures desired_grf;               // the QP's forces in the same cones
  double mu_controller_min = 0.0, mu_controller_max = 0.0;  // over the loaded contacts judged
  double mu_true_min = 0.0, mu_true_max = 0.0;
  std::uint64_t force_tracking_samples = 0;   // (tick, stance foot) pairs
  FootForces force_error_rms_N{zero_per_foot()};
  FootForces force_error_max_N{zero_per_foot()};
  // Tracking
  double max_com_error_m = 0.0;
  double max_com_error_at_s = 0.0;
  double rms_com_error_m = 0.0;
  double max_orientation_error_deg = 0.0;
  // Estimator
  bool has_estimator = false;
  std::uint64_t estimator_ticks = 0;
  double velocity_rmse_m_s = 0.0;
  double max_height_error_m = 0.0;
  double max_roll_pitch_error_deg = 0.0;
  double horizontal_drift_m = 0.0;
  double horizontal_drift_percent = 0.0;
  // Torques
  double feedback_ratio = 0.0;
  double joint_feedback_ratio = 0.0;
  double swing_feedback_ratio = 0.0;
  std::array<double, kNumLegs> feedback_ratio_per_leg{};
  std::uint64_t feedback_ticks = 0;
  // Wall clock
  Percentiles qp_solve_time_us;
  Percentiles latency_us;
  std::uint64_t deadline_misses = 0;
};

// One JSON object, fixed key order and number formats, so two identical runs print identical
// text for every figure but the wall-clock ones.
std::string to_json(const Summary& summary);

class RunEvaluator {
 public:
  explicit RunEvaluator(const EvaluationConfig& config = {});

  void add_truth(const GroundTruth& truth);
  void add_reference(const PlannerReference& reference);
  void add_grf(const GrfReport& grf);
  void add_estimate(const BaseState& estimate);
  // time_ns: when the sample was written or arrived (any clock, the same for both); nullopt: no latency.
  void add_hal(const HalState& hal, std::optional<std::int64_t> time_ns = std::nullopt);
  void add_command(const JointCommand& command, std::optional<std::int64_t> time_ns = std::nullopt);
  // A sample that failed validation: the run is not finite.
  void add_invalid() { finite_ = false; }

  Summary summary() const;
  bool fell() const { return fell_; }
  double sim_time_s() const { return sim_time_s_; }
  double distance_m() const;

 private:
  // Samples of the last kWindow ticks, to pair what arrives in any order by tick.
  static constexpr std::size_t kWindow = 512;
  template <typename T>
  struct TickRing {
    std::array<std::optional<T>, kWindow> slots{};
    void put(std::uint64_t tick, const T& value) { slots[tick % kWindow] = value; }
    const T* find(std::uint64_t tick, std::uint64_t (*tick_of)(const T&)) const {
      const auto& slot = slots[tick % kWindow];
      return slot && tick_of(*slot) == tick ? &*slot : nullptr;
    }
  };
  struct StancePhase {
    bool active = false;
    bool judged = false;  // has ticks after settle_s
    Eigen::Vector3d slip_W{Eigen::Vector3d::Zero()};           // after settle_s
    Eigen::Vector3d slip_from_touchdown_W{Eigen::Vector3d::Zero()};
    double path_m = 0.0;
  };
  // Running counts of one ConeFigures.
  struct ConeCount {
    std::uint64_t contacts = 0, in_controller = 0, in_true = 0;
    double max_ratio = 0.0, max_ratio_at_s = 0.0;
    int max_ratio_foot = -1;
    void add(double ratio, double mu_controller, double mu_true, std::size_t foot, double t);
    ConeFigures figures() const;
  };
  struct HalSample {
    std::uint64_t tick = 0;
    JointVector q_rad{JointVector::Zero()};
    JointVector qd_rad_s{JointVector::Zero()};
    std::optional<std::int64_t> time_ns;
  };

  bool judged(std::uint64_t tick) const;
  double time_of(std::uint64_t tick) const;
  void pair_reference(const PlannerReference& reference, const GroundTruth& truth);
  void pair_estimate(const BaseState& estimate, const GroundTruth& truth);
  void close_phase(std::size_t foot, double t);
  void count_actual_cone(const GroundTruth& truth, const PlannerReference& reference);
  void try_desired_cone(std::uint64_t tick);
  void try_force_tracking(std::uint64_t grf_tick);
  void try_feedback(std::uint64_t tick);

  EvaluationConfig config_;
  bool finite_ = true;
  // Truth
  bool started_ = false;
  std::uint64_t first_tick_ = 0;
  std::uint64_t truth_ticks_ = 0;
  double sim_time_s_ = 0.0;
  Eigen::Vector3d start_p_WC_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d last_p_WC_{Eigen::Vector3d::Zero()};
  double expected_com_height_m_ = 0.0;
  bool fell_ = false;
  double fell_at_s_ = 0.0;
  TickRing<GroundTruth> truths_;
  std::array<StancePhase, kNumLegs> phases_{};
  std::uint64_t stance_phases_ = 0;
  double max_slip_m_ = 0.0, max_slip_path_m_ = 0.0, max_slip_at_s_ = 0.0;
  int max_slip_foot_ = -1;
  double max_slip_from_touchdown_m_ = 0.0;
  FootFlags touched_down_{};
  FootPositions settle_slip_W_{zero_per_foot()};
  std::array<double, kNumLegs> drift_path_m_{};
  // Planner
  TickRing<PlannerReference> references_;
  std::uint64_t crawl_ticks_ = 0;
  std::optional<PlannerMode> last_mode_;
  FootFlags last_stance_{true, true, true, true};
  std::uint64_t steps_ = 0;
  double max_com_error_m_ = 0.0, max_com_error_at_s_ = 0.0, sum_sq_com_error_ = 0.0, max_orientation_error_rad_ = 0.0;
  std::uint64_t tracking_ticks_ = 0;
  // Controller
  std::uint64_t grf_ticks_ = 0, grf_inside_ = 0, qp_failures_ = 0;
  double min_margin_N_ = std::numeric_limits<double>::infinity();
  TickRing<GrfReport> grfs_;
  ConeCount actual_cone_, desired_cone_;
  double mu_controller_min_ = std::numeric_limits<double>::infinity(), mu_controller_max_ = 0.0;
  double mu_true_min_ = std::numeric_limits<double>::infinity(), mu_true_max_ = 0.0;
  std::uint64_t force_tracking_samples_ = 0;
  std::array<std::uint64_t, kNumLegs> force_tracking_per_foot_{};
  FootForces sum_sq_force_error_{zero_per_foot()};
  FootForces max_force_error_{zero_per_foot()};
  std::vector<double> qp_solve_us_;
  TickRing<HalSample> hals_;
  TickRing<JointCommand> commands_;
  // Per leg: Σ|τ_ff|, Σ|τ_joint|, Σ|τ_swing| (feedback ratio).
  std::array<double, kNumLegs> torque_ff_sum_{}, torque_joint_sum_{}, torque_swing_sum_{};
  std::uint64_t feedback_ticks_ = 0;
  std::vector<double> latency_us_;
  // Estimator
  TickRing<BaseState> estimates_;
  std::uint64_t estimator_ticks_ = 0;
  double sum_sq_velocity_error_ = 0.0, max_height_error_m_ = 0.0, max_roll_pitch_error_rad_ = 0.0;
  bool has_first_estimate_ = false;
  Eigen::Vector3d first_position_error_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d last_position_error_{Eigen::Vector3d::Zero()};
  bool any_estimate_ = false;
};

}  // namespace groove::evaluation
