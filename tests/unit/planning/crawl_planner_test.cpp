// The crawl planner on HyQ with a perfect-tracking robot (perfect_tracking.hpp): whole gait cycles
// on flat ground and in the 50° V-groove (with and without the terrain description), checked
// against the stability margin of every support triangle, CoM and swing continuity, terrain
// normals, touch-down handling, the mode machine, allocation and configuration errors.
#include "groove/planning/crawl_planner.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "groove/model/centroidal.hpp"
#include "groove/model/configuration.hpp"
#include "groove/model/kinematics.hpp"
#include "groove/planning/min_jerk.hpp"
#include "groove/planning/support_triangle.hpp"
#include "groove/terrain/terrain_yaml.hpp"
#include "groove/testing/allocation_counter.hpp"
#include "perfect_tracking.hpp"

namespace groove::planning {
namespace {

using testing::kFootRadius;
using testing::PerfectTracking;

constexpr double kDeg = std::numbers::pi / 180.0;
// Step length of the test crawls: with HyQ's legs at the standing height, longer steps bring the
// feet to their HFE limits during the swing and the planner shortens them.
constexpr double kStep = 0.15;

terrain::Terrain flat_ground() { return terrain::Terrain({terrain::make_flat("ground", 0.0, 0.8)}); }
terrain::Terrain vgroove() { return terrain::load_terrain_file(testing::source_path("deploy/config/terrain_vgroove50.yaml")); }

OperatorCommand command(OperatorAction action, double step_length_m = 0.0, double yaw_rate = 0.0) {
  OperatorCommand c;
  c.action = action;
  c.step_length_m = step_length_m;
  c.yaw_rate_rad_s = yaw_rate;
  return c;
}

int stance_count(const PlannerReference& r) {
  int n = 0;
  for (const bool s : r.stance) n += s ? 1 : 0;
  return n;
}

// Margin of p inside the convex hull of four points (negative outside).
double hull_margin(const Eigen::Vector2d& p, const std::array<Eigen::Vector2d, 4>& v) {
  const auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = i + 1; j < 4; ++j) {
      const Eigen::Vector2d e = v[j] - v[i];
      double side = 0.0;
      bool hull_edge = true;
      for (std::size_t k = 0; k < 4; ++k) {
        if (k == i || k == j) continue;
        const double s = cross(e, v[k] - v[i]);
        if (side == 0.0) side = s;
        if (s * side < 0.0) hull_edge = false;
      }
      if (hull_edge) margin = std::min(margin, (side > 0.0 ? 1.0 : -1.0) * cross(e, p - v[i]) / e.norm());
    }
  }
  return margin;
}

// The loop: planner tick k on the robot state of tick k, then the robot placed for tick k + 1.
class Loop {
 public:
  Loop(const model::Model& model, const model::JointMapSpec& spec, terrain::Terrain truth, const CrawlConfig& config,
       const terrain::Terrain* planner_terrain, bool with_controller = false, const control::WbcConfig& wbc_config = {})
      : robot(model, spec, std::move(truth), with_controller, wbc_config), planner(model, spec) {
    planner.configure(config, planner_terrain);
  }

  // HyQ's nominal stance on the true terrain, centred at (x0, 0), CoM com_height_m above the feet.
  void stand_nominal(double com_height_m, double x0 = 0.0) {
    FootPositions feet;
    double z = 0.0;
    for (const Leg leg : kLegs) {
      const auto i = static_cast<std::size_t>(index(leg));
      feet[i] = robot.foot_on_terrain(x0 + (is_front(leg) ? 0.3674 : -0.3674), is_left(leg) ? 0.3233 : -0.3233);
      z += 0.25 * feet[i].z();
    }
    ASSERT_TRUE(robot.stand(Eigen::Vector3d(x0, 0.0, z + com_height_m), feet));
  }

  void tick() {
    status = planner.step(robot.base(), robot.hal(), k, reference);
    if (after_step) after_step();
    PlannerReference placed = reference;
    if (move_feet) move_feet(placed);
    ik_ok = robot.place(placed) && ik_ok;
    history.push_back(reference);
    steps.push_back(planner.steps_completed());
    ++k;
  }

  bool run_until(const std::function<bool()>& done, int max_ticks) {
    for (int n = 0; n < max_ticks; ++n) {
      tick();
      if (done()) return true;
    }
    return false;
  }

  PerfectTracking robot;
  CrawlPlanner planner;
  PlannerReference reference;
  PlannerStatus status = PlannerStatus::kWaiting;
  std::uint64_t k = 0;
  bool ik_ok = true;
  std::vector<PlannerReference> history;
  std::vector<std::uint64_t> steps;  // touch-downs so far, per tick
  std::function<void()> after_step;  // between the planner's step and the robot's placement
  std::function<void(PlannerReference&)> move_feet;  // where the feet really go, if not the reference
};

struct RunChecks {
  double min_swing_margin = std::numeric_limits<double>::infinity();  // CoM to its support triangle
  double min_shift_margin = std::numeric_limits<double>::infinity();  // CoM to the four-foot polygon
  int swing_ticks = 0;
  int min_stance = kNumLegs;
  double max_com_acceleration_jump = 0.0;  // |a(k+1) − a(k)|
  double max_com_velocity_fd_error = 0.0;  // |v(k) − central difference of p|
  double max_com_acceleration_fd_error = 0.0;
  double max_swing_velocity_jump = 0.0;    // same swing leg, consecutive ticks
  double max_orientation_fd_error = 0.0;   // |ω(k) − rotation rate from q|
  // Force handover: a foot's load fraction next to a stance switch, its largest change per tick
  // while in stance, and how many lift-offs and touch-downs there were.
  double max_load_fraction_at_switch = 0.0;
  double max_load_fraction_step = 0.0;
  double min_load_fraction = 1.0;
  int lift_offs = 0;
  int touch_downs = 0;
};

RunChecks analyse(const std::vector<PlannerReference>& h, double dt) {
  RunChecks c;
  for (std::size_t k = 0; k < h.size(); ++k) {
    const PlannerReference& r = h[k];
    const bool gait = r.mode == PlannerMode::kCrawl || r.mode == PlannerMode::kStopping;
    const int n = stance_count(r);
    if (gait) c.min_stance = std::min(c.min_stance, n);
    if (gait && n == 3) {
      Triangle2 t;
      std::size_t j = 0;
      for (std::size_t i = 0; i < kNumLegs; ++i) {
        if (r.stance[i]) t[j++] = r.p_WF[i].head<2>();
      }
      c.min_swing_margin = std::min(c.min_swing_margin, support_margin(r.p_WC.head<2>(), t));
      ++c.swing_ticks;
    }
    if (gait && n == 4) {
      std::array<Eigen::Vector2d, 4> quad;
      for (std::size_t i = 0; i < kNumLegs; ++i) quad[i] = r.p_WF[i].head<2>();
      c.min_shift_margin = std::min(c.min_shift_margin, hull_margin(r.p_WC.head<2>(), quad));
    }
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      if (r.stance[i]) c.min_load_fraction = std::min(c.min_load_fraction, r.load_fraction[i]);
    }
    if (k + 1 < h.size() && gait) {
      for (std::size_t i = 0; i < kNumLegs; ++i) {
        const PlannerReference& next = h[k + 1];
        if (r.stance[i] && !next.stance[i]) {
          ++c.lift_offs;
          c.max_load_fraction_at_switch = std::max(c.max_load_fraction_at_switch, r.load_fraction[i]);
        } else if (!r.stance[i] && next.stance[i]) {
          ++c.touch_downs;
          c.max_load_fraction_at_switch = std::max(c.max_load_fraction_at_switch, next.load_fraction[i]);
        } else if (r.stance[i] && next.stance[i]) {
          c.max_load_fraction_step =
              std::max(c.max_load_fraction_step, std::abs(next.load_fraction[i] - r.load_fraction[i]));
        }
      }
    }
    if (k + 1 < h.size()) {
      c.max_com_acceleration_jump = std::max(c.max_com_acceleration_jump, (h[k + 1].a_WC - r.a_WC).norm());
      for (std::size_t i = 0; i < kNumLegs; ++i) {
        if (!r.stance[i] && !h[k + 1].stance[i]) {
          c.max_swing_velocity_jump = std::max(c.max_swing_velocity_jump, (h[k + 1].v_WF[i] - r.v_WF[i]).norm());
        }
      }
    }
    if (k > 0 && k + 1 < h.size() && h[k - 1].mode != PlannerMode::kIdle) {
      c.max_com_velocity_fd_error =
          std::max(c.max_com_velocity_fd_error, (r.v_WC - (h[k + 1].p_WC - h[k - 1].p_WC) / (2 * dt)).norm());
      c.max_com_acceleration_fd_error =
          std::max(c.max_com_acceleration_fd_error, (r.a_WC - (h[k + 1].v_WC - h[k - 1].v_WC) / (2 * dt)).norm());
      const Eigen::AngleAxisd dq(h[k + 1].q_WB * h[k - 1].q_WB.conjugate());
      const Eigen::Vector3d w_fd = dq.angle() * dq.axis() / (2 * dt);
      c.max_orientation_fd_error = std::max(c.max_orientation_fd_error, (r.w_WB - w_fd).norm());
    }
  }
  return c;
}

class CrawlPlannerTest : public ::testing::Test {
 protected:
  CrawlPlannerTest() : model_(model::load_urdf(testing::hyq_urdf())), spec_(model::load_joint_map(testing::hyq_joint_map())) {}

  static CrawlConfig config() {
    CrawlConfig c;
    c.rate_hz = 500.0;  // half the HAL rate keeps the tests short; the checks scale with dt
    return c;
  }

  // Stands up (from standing), crawls `steps` steps of step_length_m and returns the checks.
  RunChecks crawl(Loop& loop, int steps, double step_length_m) {
    loop.stand_nominal(loop.planner.config().com_height_m);
    EXPECT_EQ(loop.planner.submit(command(OperatorAction::kCrawl, step_length_m)), CommandStatus::kAccepted);
    const CrawlConfig& c = loop.planner.config();
    const double search_s = kMinJerkPeakRate * c.search_depth_m / c.search_speed_m_s;
    const int ticks_per_step = static_cast<int>((c.shift_duration_s + c.swing_duration_s + search_s) * c.rate_hz);
    EXPECT_TRUE(loop.run_until([&] { return loop.planner.steps_completed() >= static_cast<std::uint64_t>(steps); },
                               (steps + 3) * ticks_per_step))
        << "mode " << to_string(loop.planner.mode()) << ", halt: " << to_string(loop.planner.halt_reason());
    EXPECT_TRUE(loop.ik_ok) << "a leg could not reach its reference";
    return analyse(loop.history, 1.0 / loop.planner.config().rate_hz);
  }

  void expect_static_stability_and_smoothness(const RunChecks& c, const CrawlConfig& config) {
    RecordProperty("min_swing_margin_m", std::to_string(c.min_swing_margin));
    RecordProperty("min_shift_margin_m", std::to_string(c.min_shift_margin));
    RecordProperty("max_com_acceleration_jump_m_s2", std::to_string(c.max_com_acceleration_jump));
    RecordProperty("max_swing_velocity_jump_m_s", std::to_string(c.max_swing_velocity_jump));
    EXPECT_GT(c.swing_ticks, 0);
    EXPECT_EQ(c.min_stance, 3) << "a swing with fewer than three stance feet";
    EXPECT_GE(c.min_swing_margin, config.stability_margin_m - 1e-9) << "CoM projection too close to a triangle edge";
    EXPECT_GE(config.stability_margin_m, 0.04);
    EXPECT_GE(c.min_shift_margin, config.stability_margin_m - 1e-9) << "CoM too close to the four-foot polygon's edge";
    // C²: the acceleration changes by at most (peak jerk of a shift) × dt per tick; a jump would be
    // of the order of the peak acceleration (~1 m/s²).
    const double dt = 1.0 / config.rate_hz;
    EXPECT_LT(c.max_com_acceleration_jump, 30.0 * dt);
    EXPECT_LT(c.max_com_velocity_fd_error, 1e-4);
    EXPECT_LT(c.max_com_acceleration_fd_error, 0.03);
    EXPECT_LT(c.max_orientation_fd_error, 1e-4);
    EXPECT_LT(c.max_swing_velocity_jump, 15.0 * dt) << "swing foot velocity jumps";
    // Handover: every lift-off and touch-down happens at the smallest load fraction, and the
    // fraction moves at most at a minimum-jerk ramp's peak rate (1.875 / duration).
    EXPECT_GT(c.lift_offs, 0);
    EXPECT_GT(c.touch_downs, 0);
    EXPECT_LE(c.max_load_fraction_at_switch, kMinLoadFraction + 1.875 * dt / config.load_duration_s);
    EXPECT_GE(c.min_load_fraction, kMinLoadFraction);
    const double shortest_ramp_s = std::min(config.load_duration_s, config.unload_duration_s);
    EXPECT_LE(c.max_load_fraction_step, 1.875 * dt / shortest_ramp_s + 1e-9) << "a stance foot's load jumps";
  }

  model::Model model_;
  model::JointMapSpec spec_;
};

TEST_F(CrawlPlannerTest, DefaultStanceIsHyQsStandingPose) {
  // FACTS.md §5.1: HAA −0.2, HFE ±0.75, KFE ∓1.5 puts the feet at (±0.3674, ±0.3233) and the CoM
  // com_height_m above them.
  Eigen::VectorXd q = model::neutral(model_);
  const model::JointMap map(model_, spec_);
  JointVector joints;
  for (const Leg leg : kLegs) {
    const double sign = is_front(leg) ? 1.0 : -1.0;
    joints.segment<3>(joint_index(leg, LegJoint::HAA)) << -0.2, sign * 0.75, -sign * 1.5;
  }
  map.set_positions(joints, q);
  model::Data data(model_);
  const Eigen::Vector3d com = model::center_of_mass(model_, data, q);
  double feet_z = 0.0;
  const CrawlConfig c;
  for (const Leg leg : kLegs) {
    const Eigen::Vector3d p = model::frame_pose(model_, data, map.foot_frame(leg)).p;
    EXPECT_NEAR(std::abs(p.x()), c.foot_offset_x_m, 1e-4);
    EXPECT_NEAR(std::abs(p.y()), c.foot_offset_y_m, 1e-4);
    feet_z += 0.25 * p.z();
  }
  EXPECT_NEAR(com.z() - feet_z, c.com_height_m, 1e-3);
}

TEST_F(CrawlPlannerTest, FlatGroundTwoCycles) {
  const terrain::Terrain terrain = flat_ground();
  Loop loop(model_, spec_, flat_ground(), config(), &terrain);
  const RunChecks c = crawl(loop, 8, kStep);
  expect_static_stability_and_smoothness(c, loop.planner.config());
  // Two cycles: every foot two steps ahead of where it started, on the ground.
  for (const Leg leg : kLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    EXPECT_NEAR(loop.reference.p_WF[i].x(), (is_front(leg) ? 0.3674 : -0.3674) + 2 * kStep, 1e-6) << kLegNames[i];
    EXPECT_NEAR(loop.reference.p_WF[i].z(), kFootRadius, 1e-5) << kLegNames[i];
    EXPECT_TRUE(loop.reference.n_W[i].isApprox(Eigen::Vector3d::UnitZ()));
    EXPECT_DOUBLE_EQ(loop.reference.mu[i], 0.5);
  }
  // The distance the scenario stop uses: the largest horizontal distance of the CoM reference from
  // where the crawl started, the sway included.
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  double farthest = 0.0;
  for (const PlannerReference& r : loop.history) {
    if (r.mode != PlannerMode::kCrawl) {
      start = r.p_WC.head<2>();
      continue;
    }
    farthest = std::max(farthest, (r.p_WC.head<2>() - start).norm());
  }
  EXPECT_NEAR(loop.planner.distance_travelled(), farthest, 1e-12);
  EXPECT_GT(farthest, kStep);
}

// Backwards (a negative forward speed): the mirrored leg order, so that the trailing leg of a side
// (now the front one) steps first, with every stability and smoothness check of the forward crawl.
TEST_F(CrawlPlannerTest, FlatGroundBackwardsInTheMirroredLegOrder) {
  const terrain::Terrain terrain = flat_ground();
  Loop loop(model_, spec_, flat_ground(), config(), &terrain);
  const CrawlConfig& c = loop.planner.config();
  loop.stand_nominal(c.com_height_m);
  OperatorCommand back = command(OperatorAction::kCrawl);
  const double cycle_s = kNumLegs * (c.shift_duration_s + c.swing_duration_s);
  back.forward_speed_m_s = -kStep / cycle_s;
  ASSERT_EQ(loop.planner.submit(back), CommandStatus::kAccepted);
  std::vector<std::size_t> swing_order;
  loop.after_step = [&] {
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      const bool lifted = !loop.reference.stance[i] && (loop.history.empty() || loop.history.back().stance[i]);
      if (lifted && loop.reference.mode == PlannerMode::kCrawl) swing_order.push_back(i);
    }
  };
  ASSERT_TRUE(loop.run_until([&] { return loop.planner.steps_completed() >= 8; }, 20000))
      << to_string(loop.planner.halt_reason());
  EXPECT_TRUE(loop.ik_ok);
  expect_static_stability_and_smoothness(analyse(loop.history, 1.0 / c.rate_hz), c);
  const auto at = [](Leg leg) { return static_cast<std::size_t>(index(leg)); };
  const std::vector<std::size_t> mirrored{at(Leg::LF), at(Leg::LH), at(Leg::RF), at(Leg::RH),
                                          at(Leg::LF), at(Leg::LH), at(Leg::RF), at(Leg::RH)};
  EXPECT_EQ(swing_order, mirrored);
  for (const Leg leg : kLegs) {
    const auto i = at(leg);
    EXPECT_NEAR(loop.reference.p_WF[i].x(), (is_front(leg) ? 0.3674 : -0.3674) - 2 * kStep, 1e-6) << kLegNames[i];
    EXPECT_NEAR(loop.reference.p_WF[i].z(), kFootRadius, 1e-5) << kLegNames[i];
  }
}

TEST_F(CrawlPlannerTest, GrooveWithTerrainDescriptionUsesTheWallNormals) {
  const terrain::Terrain terrain = vgroove();
  Loop loop(model_, spec_, vgroove(), config(), &terrain);
  const RunChecks c = crawl(loop, 8, kStep);
  expect_static_stability_and_smoothness(c, loop.planner.config());
  const Eigen::Vector3d left(0.0, -std::sin(50 * kDeg), std::cos(50 * kDeg));
  const Eigen::Vector3d right(0.0, std::sin(50 * kDeg), std::cos(50 * kDeg));
  // Every tick, every foot: on its wall, with that wall's normal.
  for (const PlannerReference& r : loop.history) {
    if (r.mode == PlannerMode::kIdle) continue;
    for (const Leg leg : kLegs) {
      const auto i = static_cast<std::size_t>(index(leg));
      ASSERT_LT((r.n_W[i] - (is_left(leg) ? left : right)).norm(), 1e-12) << kLegNames[i] << " tick " << r.tick;
    }
  }
  // Lift-off and approach along the wall normal, not the vertical.
  double worst_lift_off_deg = 0.0;
  for (std::size_t k = 1; k + 1 < loop.history.size(); ++k) {
    for (const Leg leg : kLegs) {
      const auto i = static_cast<std::size_t>(index(leg));
      if (loop.history[k - 1].stance[i] && !loop.history[k].stance[i]) {
        const Eigen::Vector3d v = loop.history[k + 5].v_WF[i];
        const Eigen::Vector3d n = is_left(leg) ? left : right;
        worst_lift_off_deg = std::max(worst_lift_off_deg, std::acos(std::min(1.0, v.normalized().dot(n))) / kDeg);
      }
    }
  }
  EXPECT_LT(worst_lift_off_deg, 1e-3);
}

TEST_F(CrawlPlannerTest, GrooveWithoutTerrainEstimatesEachWallWithin1Degree) {
  // No terrain description: the planner starts with the vertical (the side's two footholds are
  // collinear), probes up and down each wall, and from the first touch-down of a side on it has
  // that wall's plane.
  Loop loop(model_, spec_, vgroove(), config(), nullptr);
  const RunChecks c = crawl(loop, 8, kStep);
  expect_static_stability_and_smoothness(c, loop.planner.config());
  const Eigen::Vector3d left(0.0, -std::sin(50 * kDeg), std::cos(50 * kDeg));
  const Eigen::Vector3d right(0.0, std::sin(50 * kDeg), std::cos(50 * kDeg));
  ASSERT_EQ(loop.planner.side_plane(true).kind, PlaneFitKind::kPlane);
  ASSERT_EQ(loop.planner.side_plane(false).kind, PlaneFitKind::kPlane);
  const auto angle_deg = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) / kDeg;
  };
  EXPECT_LT(angle_deg(loop.planner.side_plane(true).n_W, left), 1.0);
  EXPECT_LT(angle_deg(loop.planner.side_plane(false).n_W, right), 1.0);
  // From the second cycle on, every stance foot's normal is its wall's within 1°.
  double worst = 0.0;
  for (std::size_t k = 0; k < loop.history.size(); ++k) {
    const PlannerReference& r = loop.history[k];
    if (r.mode != PlannerMode::kCrawl || loop.steps[k] < 4) continue;
    for (const Leg leg : kLegs) {
      const auto i = static_cast<std::size_t>(index(leg));
      if (r.stance[i]) worst = std::max(worst, angle_deg(r.n_W[i], is_left(leg) ? left : right));
    }
  }
  EXPECT_LT(worst, 1.0);
  // The footholds are on the walls (the perfect-tracking robot cannot enter the terrain).
  for (const Leg leg : kLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    const Eigen::Vector3d n = is_left(leg) ? left : right;
    const Eigen::Vector3d edge(0.0, is_left(leg) ? 0.15 : -0.15, 0.0);
    EXPECT_NEAR((loop.reference.p_WF[i] - edge).dot(n), kFootRadius, 1e-5) << kLegNames[i];
  }
}

// The HAL left active mid-crawl: abandon_plan() (the planner process does that) keeps the walls'
// planes, so the stand-up that follows gives every foot its wall's normal from its first tick,
// where reset() would start over from the vertical.
TEST_F(CrawlPlannerTest, AbandonedPlanKeepsTheWallsForTheNextStandUp) {
  Loop loop(model_, spec_, vgroove(), config(), nullptr);
  crawl(loop, 6, kStep);
  const Eigen::Vector3d left(0.0, -std::sin(50 * kDeg), std::cos(50 * kDeg));
  const Eigen::Vector3d right(0.0, std::sin(50 * kDeg), std::cos(50 * kDeg));
  const auto angle_deg = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) / kDeg;
  };
  // Abandoned where the robot is (a shift or a swing): feet back on the walls, as the HAL lowers it.
  loop.planner.abandon_plan();
  EXPECT_EQ(loop.planner.mode(), PlannerMode::kIdle);
  ASSERT_EQ(loop.planner.side_plane(true).kind, PlaneFitKind::kPlane);
  PlannerReference placed = loop.reference;
  for (const Leg leg : kLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    placed.p_WF[i] = loop.robot.foot_on_terrain(placed.p_WF[i].x(), placed.p_WF[i].y());
  }
  placed.mode = PlannerMode::kIdle;
  ASSERT_TRUE(loop.robot.place(placed));
  loop.history.clear();
  ASSERT_EQ(loop.planner.submit(command(OperatorAction::kStand)), CommandStatus::kAccepted);
  ASSERT_TRUE(loop.run_until([&] { return loop.planner.mode() == PlannerMode::kStand; }, 5000));
  double worst = 0.0;
  for (const PlannerReference& r : loop.history) {
    for (const Leg leg : kLegs) {
      const auto i = static_cast<std::size_t>(index(leg));
      worst = std::max(worst, angle_deg(r.n_W[i], is_left(leg) ? left : right));
    }
  }
  EXPECT_LT(worst, 1.0) << "a stand-up normal off its wall";
  // reset() forgets them: the same stand-up starts from the vertical.
  loop.planner.reset();
  loop.planner.submit(command(OperatorAction::kStand));
  loop.tick();
  EXPECT_GT(angle_deg(loop.reference.n_W[0], left), 45.0);
}

TEST_F(CrawlPlannerTest, SlidingStanceFeetGiveTheWallsPlanes) {
  // No terrain description, so the stand-up starts with vertical normals on the 50° walls and the
  // feet slide down them (here: 2 cm/s down the slope for the first second, as the simulated robot
  // does). The positions they slide through are points of the walls.
  Loop loop(model_, spec_, vgroove(), config(), nullptr);
  loop.stand_nominal(loop.planner.config().com_height_m);
  const double rate = loop.planner.config().rate_hz;
  const FootPositions start = loop.robot.feet();
  loop.move_feet = [&](PlannerReference& r) {
    const double t = static_cast<double>(r.tick) / rate;
    for (const Leg leg : kLegs) {
      const auto i = static_cast<std::size_t>(index(leg));
      const double side = is_left(leg) ? 1.0 : -1.0;
      const Eigen::Vector3d down_slope(0.0, -side * std::cos(50 * kDeg), -std::sin(50 * kDeg));
      r.p_WF[i] = start[i] + 0.02 * std::min(t, 1.0) * down_slope;
    }
  };
  loop.planner.submit(command(OperatorAction::kStand));
  ASSERT_TRUE(loop.run_until([&] { return loop.planner.mode() == PlannerMode::kStand; }, 5000));
  const Eigen::Vector3d left(0.0, -std::sin(50 * kDeg), std::cos(50 * kDeg));
  const Eigen::Vector3d right(0.0, std::sin(50 * kDeg), std::cos(50 * kDeg));
  EXPECT_EQ(loop.planner.side_plane(true).kind, PlaneFitKind::kPlane);
  EXPECT_LT(std::acos(std::min(1.0, loop.planner.side_plane(true).n_W.dot(left))) / kDeg, 1.0);
  EXPECT_LT(std::acos(std::min(1.0, loop.planner.side_plane(false).n_W.dot(right))) / kDeg, 1.0);
  // The footholds follow the feet.
  for (const Leg leg : kLegs) {
    const auto i = static_cast<std::size_t>(index(leg));
    EXPECT_LT((loop.reference.p_WF[i] - loop.robot.feet()[i]).norm(), loop.planner.config().plane_sample_spacing_m);
  }
}

// ---- touch-down --------------------------------------------------------------------------------

// Flat ground with a rectangular patch at height patch_z over x ∈ [x0, x1], y ∈ [y0, y1]: a raised
// block (patch_z > 0) or a pit (patch_z < 0, the ground is absent over the patch).
terrain::Terrain ground_with_patch(double x0, double x1, double y0, double y1, double patch_z) {
  static constexpr double inf = std::numeric_limits<double>::infinity();
  const auto box = [](double ax, double bx, double ay, double by) {
    return Eigen::AlignedBox3d(Eigen::Vector3d(ax, ay, -inf), Eigen::Vector3d(bx, by, inf));
  };
  std::vector<terrain::Surface> surfaces;
  surfaces.push_back(terrain::make_flat("patch", patch_z, 0.8, box(x0, x1, y0, y1)));
  if (patch_z > 0.0) {
    surfaces.push_back(terrain::make_flat("ground", 0.0, 0.8));
  } else {
    surfaces.push_back(terrain::make_flat("behind", 0.0, 0.8, box(-inf, x0, -inf, inf)));
    surfaces.push_back(terrain::make_flat("ahead", 0.0, 0.8, box(x1, inf, -inf, inf)));
    surfaces.push_back(terrain::make_flat("right", 0.0, 0.8, box(x0, x1, -inf, y0)));
    surfaces.push_back(terrain::make_flat("left", 0.0, 0.8, box(x0, x1, y1, inf)));
  }
  return terrain::Terrain(std::move(surfaces));
}

// The first step (LH) of a crawl whose planner believes the ground flat, onto a patch around
// LH's target (−0.3674 + kStep, 0.3233). Returns the loop after LH's touch-down, or after
// max_ticks.
struct FirstStep {
  std::uint64_t lift_off_tick = 0;
  std::uint64_t touch_down_tick = 0;
};

FirstStep first_step(Loop& loop) {
  FirstStep result;
  const std::size_t lh = static_cast<std::size_t>(index(Leg::LH));
  loop.stand_nominal(loop.planner.config().com_height_m);
  loop.planner.submit(command(OperatorAction::kCrawl, kStep));
  loop.run_until([&] { return loop.planner.steps_completed() >= 1 || loop.planner.mode() == PlannerMode::kHalted; },
                 20000);
  for (std::size_t k = 1; k < loop.history.size(); ++k) {
    if (loop.history[k - 1].stance[lh] && !loop.history[k].stance[lh]) result.lift_off_tick = loop.history[k].tick;
    if (!loop.history[k - 1].stance[lh] && loop.history[k].stance[lh]) result.touch_down_tick = loop.history[k].tick;
  }
  return result;
}

TEST_F(CrawlPlannerTest, EarlyContactEndsTheSwingWhereTheFootIs) {
  const terrain::Terrain believed = flat_ground();
  Loop loop(model_, spec_, ground_with_patch(-0.28, -0.15, 0.26, 0.39, 0.04), config(), &believed);
  const FirstStep step = first_step(loop);
  ASSERT_EQ(loop.planner.steps_completed(), 1u);
  const double swing_ticks = loop.planner.config().swing_duration_s * loop.planner.config().rate_hz;
  const double duration = static_cast<double>(step.touch_down_tick - step.lift_off_tick);
  EXPECT_GT(duration, loop.planner.config().early_contact_fraction * swing_ticks);
  EXPECT_LT(duration, swing_ticks) << "the swing did not end early";
  const Eigen::Vector3d foothold = loop.reference.p_WF[static_cast<std::size_t>(index(Leg::LH))];
  EXPECT_NEAR(foothold.z(), 0.04 + kFootRadius, 1e-4) << "on the block";
  EXPECT_NEAR(foothold.x(), -0.3674 + kStep, 1e-3);
}

TEST_F(CrawlPlannerTest, LateContactIsFoundByTheSearch) {
  const terrain::Terrain believed = flat_ground();
  Loop loop(model_, spec_, ground_with_patch(-0.27, -0.16, 0.26, 0.39, -0.03), config(), &believed);
  const FirstStep step = first_step(loop);
  ASSERT_EQ(loop.planner.steps_completed(), 1u);
  const double swing_ticks = loop.planner.config().swing_duration_s * loop.planner.config().rate_hz;
  EXPECT_GT(static_cast<double>(step.touch_down_tick - step.lift_off_tick), swing_ticks);
  const Eigen::Vector3d foothold = loop.reference.p_WF[static_cast<std::size_t>(index(Leg::LH))];
  EXPECT_NEAR(foothold.z(), -0.03 + kFootRadius, 1e-4) << "at the pit's floor";
  const RunChecks c = analyse(loop.history, 1.0 / loop.planner.config().rate_hz);
  EXPECT_LT(c.max_swing_velocity_jump, 15.0 / loop.planner.config().rate_hz) << "swing into search is C¹";
}

TEST_F(CrawlPlannerTest, NoContactWithinTheSearchHaltsSafely) {
  const terrain::Terrain believed = flat_ground();
  Loop loop(model_, spec_, ground_with_patch(-0.27, -0.16, 0.26, 0.39, -0.3), config(), &believed);
  first_step(loop);
  ASSERT_EQ(loop.planner.mode(), PlannerMode::kHalted);
  EXPECT_EQ(loop.planner.halt_reason(), HaltReason::kTouchDownNotFound);
  EXPECT_EQ(loop.status, PlannerStatus::kHalted);
  const std::size_t lh = static_cast<std::size_t>(index(Leg::LH));
  const PlannerReference halted = loop.reference;
  // The searching foot went search_depth_m past the target and stays there, in swing.
  EXPECT_NEAR(halted.p_WF[lh].z(), kFootRadius - loop.planner.config().search_depth_m, 1e-9);
  for (int k = 0; k < 200; ++k) loop.tick();
  const PlannerReference& r = loop.reference;
  EXPECT_EQ(r.mode, PlannerMode::kHalted);
  EXPECT_FALSE(r.stance[lh]);
  EXPECT_EQ(stance_count(r), 3);
  EXPECT_TRUE(r.p_WF[lh].isApprox(halted.p_WF[lh]));
  EXPECT_EQ(r.v_WF[lh].norm(), 0.0);
  EXPECT_EQ(r.v_WC.norm(), 0.0);
  EXPECT_EQ(r.a_WC.norm(), 0.0);
  EXPECT_TRUE(r.p_WC.isApprox(halted.p_WC));
  Triangle2 t;
  std::size_t j = 0;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    if (r.stance[i]) t[j++] = r.p_WF[i].head<2>();
  }
  EXPECT_GE(support_margin(r.p_WC.head<2>(), t), loop.planner.config().stability_margin_m - 1e-9);
  // Only reset() leaves kHalted.
  EXPECT_EQ(loop.planner.submit(command(OperatorAction::kStand)), CommandStatus::kRejected);
  EXPECT_EQ(loop.planner.submit(command(OperatorAction::kCrawl, kStep)), CommandStatus::kRejected);
  loop.planner.reset();
  EXPECT_EQ(loop.planner.mode(), PlannerMode::kIdle);
}

// The safe stop: LH in mid-swing when the stance stops holding the robot (`fault` makes the
// robot's base state report it each tick from then on). The swing foot must come straight down
// onto the ground below it, become stance, and every foot's load go back to full continuously,
// with the CoM reference at rest: the robot ends on four feet.
struct SafeStop {
  HaltReason reason = HaltReason::kNone;
  std::uint64_t fault_tick = 0;
  std::uint64_t halt_tick = 0;
  std::uint64_t landed_tick = 0;
  Eigen::Vector3d swing_at_halt_W{Eigen::Vector3d::Zero()};
  Eigen::Vector3d landed_W{Eigen::Vector3d::Zero()};
  RunChecks after_halt;
};
SafeStop safe_stop(Loop& loop, const std::function<void(BaseState&)>& fault) {
  SafeStop result;
  const std::size_t lh = static_cast<std::size_t>(index(Leg::LH));
  const CrawlConfig& c = loop.planner.config();
  loop.stand_nominal(c.com_height_m);
  loop.planner.submit(command(OperatorAction::kCrawl, kStep));
  std::uint64_t lift_off = 0;
  EXPECT_TRUE(loop.run_until([&] {
    if (lift_off == 0 && !loop.reference.stance[lh]) lift_off = loop.k;
    return lift_off > 0 && loop.k - lift_off >= static_cast<std::uint64_t>(0.5 * c.swing_duration_s * c.rate_hz);
  }, 20000));
  result.fault_tick = loop.k;
  bool faulty = true;
  loop.after_step = [&] {
    if (loop.planner.mode() == PlannerMode::kHalted && result.halt_tick == 0) {
      result.halt_tick = loop.reference.tick;
      result.reason = loop.planner.halt_reason();
      result.swing_at_halt_W = loop.reference.p_WF[lh];
      faulty = false;  // what made it halt is over: the robot must now hold
    }
    if (result.halt_tick > 0 && result.landed_tick == 0 && loop.reference.stance[lh]) {
      result.landed_tick = loop.reference.tick;
      result.landed_W = loop.reference.p_WF[lh];
    }
  };
  const std::size_t halt_index = loop.history.size();
  for (int n = 0; n < static_cast<int>(3.0 * c.rate_hz); ++n) {
    if (faulty) fault(loop.robot.base());
    loop.tick();
  }
  std::vector<PlannerReference> halted(loop.history.begin() + static_cast<std::ptrdiff_t>(halt_index),
                                       loop.history.end());
  for (auto& r : halted) r.mode = PlannerMode::kCrawl;  // judged like the gait: stance switches, load steps
  result.after_halt = analyse(halted, 1.0 / c.rate_hz);
  return result;
}

void expect_lands_and_holds(const SafeStop& stop, const Loop& loop) {
  const CrawlConfig& c = loop.planner.config();
  const std::size_t lh = static_cast<std::size_t>(index(Leg::LH));
  const PlannerReference& r = loop.reference;
  EXPECT_EQ(r.mode, PlannerMode::kHalted);
  EXPECT_EQ(stance_count(r), 4) << "the swing foot did not land";
  ASSERT_GT(stop.landed_tick, stop.halt_tick);
  const double search_s = kMinJerkPeakRate * c.search_depth_m / c.search_speed_m_s;
  EXPECT_LE(static_cast<double>(stop.landed_tick - stop.halt_tick) / c.rate_hz, c.landing_duration_s + search_s);
  // Straight down on flat ground: where it was, on the ground.
  EXPECT_NEAR((stop.landed_W - stop.swing_at_halt_W).head<2>().norm(), 0.0, 1e-3);
  EXPECT_NEAR(stop.landed_W.z(), kFootRadius, 2e-3);
  EXPECT_LT(stop.swing_at_halt_W.z(), kFootRadius + c.step_height_m + 1e-6);
  EXPECT_GT(stop.swing_at_halt_W.z(), kFootRadius + 0.5 * c.step_height_m) << "the fault came in mid-swing";
  // Loads: continuous, every foot full at the end; the CoM reference at rest all along.
  EXPECT_LE(stop.after_halt.max_load_fraction_at_switch, kMinLoadFraction + 1.875 / (c.rate_hz * c.load_duration_s));
  EXPECT_LE(stop.after_halt.max_load_fraction_step, 1.875 / (c.rate_hz * c.load_duration_s) + 1e-9);
  for (std::size_t i = 0; i < kNumLegs; ++i) EXPECT_DOUBLE_EQ(r.load_fraction[i], 1.0) << "leg " << i;
  EXPECT_EQ(r.v_WC.norm(), 0.0);
  EXPECT_EQ(r.v_WF[lh].norm(), 0.0);
  EXPECT_TRUE(loop.ik_ok);
}

TEST_F(CrawlPlannerTest, SlidingStanceFootInASwingLandsItAndHoldsOnFourFeet) {
  const terrain::Terrain ground = flat_ground();
  Loop loop(model_, spec_, ground, config(), &ground);
  const SafeStop stop = safe_stop(loop, [](BaseState& base) { base.status = EstimatorStatus::kDegraded; });
  EXPECT_EQ(stop.reason, HaltReason::kStanceFootSliding);
  // After max_slip_duration_s of uninterrupted reports, not before.
  const double after_s = static_cast<double>(stop.halt_tick - stop.fault_tick) / loop.planner.config().rate_hz;
  EXPECT_NEAR(after_s, loop.planner.config().max_slip_duration_s, 1.5 / loop.planner.config().rate_hz);
  expect_lands_and_holds(stop, loop);
}

TEST_F(CrawlPlannerTest, TrunkOrientationOffItsReferenceInASwingLandsItAndHoldsOnFourFeet) {
  const terrain::Terrain ground = flat_ground();
  Loop loop(model_, spec_, ground, config(), &ground);
  const double roll = loop.planner.config().max_orientation_error_rad * 1.2;
  const SafeStop stop = safe_stop(loop, [&](BaseState& base) {
    base.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX())) * base.q_WB;
  });
  EXPECT_EQ(stop.reason, HaltReason::kTrunkNotHeld);
  EXPECT_EQ(stop.halt_tick, stop.fault_tick) << "the first tick off by more than the limit halts";
  expect_lands_and_holds(stop, loop);
}

TEST_F(CrawlPlannerTest, ShortSlipReportsDoNotStopTheCrawl) {
  const terrain::Terrain ground = flat_ground();
  Loop loop(model_, spec_, ground, config(), &ground);
  // Reports just shorter than the limit, one each 0.5 s: a touch-down's settling does that.
  const auto short_ticks = static_cast<std::uint64_t>(0.9 * loop.planner.config().max_slip_duration_s * 500.0);
  std::uint64_t n = 0;
  loop.after_step = [&] {
    loop.robot.base().status = ++n % 250 < short_ticks ? EstimatorStatus::kDegraded : EstimatorStatus::kOk;
  };
  const RunChecks c = crawl(loop, 4, kStep);
  EXPECT_NE(loop.planner.mode(), PlannerMode::kHalted) << to_string(loop.planner.halt_reason());
  EXPECT_EQ(c.min_stance, 3);
}

TEST_F(CrawlPlannerTest, JointTorqueContactEstimateDetectsTouchDownAndMatchesTheControllerForces) {
  CrawlConfig c = config();
  c.contact_source = ContactSource::kJointTorque;
  const terrain::Terrain terrain = flat_ground();
  // Pure torque control (no joint impedance, the swing by Cartesian impedance), so the measured
  // torques are exactly the controller's map of its forces.
  control::WbcConfig pure_torque;
  pure_torque.joint_kp_Nm_rad.setZero();
  pure_torque.joint_kd_Nm_s_rad.setZero();
  pure_torque.kp_swing.setConstant(1500.0);
  pure_torque.kd_swing.setConstant(40.0);
  Loop loop(model_, spec_, flat_ground(), c, &terrain, /*with_controller=*/true, pure_torque);
  // The planner's estimate −J⁻ᵀ(τ − g) from the measured torques against the forces the
  // controller mapped into those torques (τ = g − Jᵀ f, J of the contact point) for the stance feet.
  double worst_force_error = 0.0;
  double max_force = 0.0;
  loop.after_step = [&] {
    const GrfReport& grf = loop.robot.grf();
    if (loop.k == 0 || grf.qp_status != QpStatus::kOptimal) return;
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      if (!grf.stance[i]) continue;
      worst_force_error = std::max(worst_force_error, (loop.planner.kinematics().f_W()[i] - grf.f_W[i]).norm());
      max_force = std::max(max_force, grf.f_W[i].norm());
    }
  };
  const RunChecks checks = crawl(loop, 4, kStep);
  expect_static_stability_and_smoothness(checks, c);
  EXPECT_GT(max_force, 200.0);
  EXPECT_LT(worst_force_error, 1e-6 * max_force);
  for (const Leg leg : kLegs) {
    EXPECT_NEAR(loop.reference.p_WF[static_cast<std::size_t>(index(leg))].z(), kFootRadius, 1e-9)
        << "touch-down on the ground " << kLegNames[static_cast<std::size_t>(index(leg))];
  }
}

// ---- modes ---------------------------------------------------------------------------------------

TEST_F(CrawlPlannerTest, CommandTableOfEveryMode) {
  using enum CommandStatus;
  struct Row {
    PlannerMode mode;
    std::array<CommandStatus, 4> expected;  // stand, crawl, stop, sit down
  };
  const std::array<Row, 7> table{{
      {PlannerMode::kIdle, {kAccepted, kAccepted, kIgnored, kIgnored}},
      {PlannerMode::kStandUp, {kIgnored, kAccepted, kIgnored, kRejected}},
      {PlannerMode::kStand, {kIgnored, kAccepted, kIgnored, kAccepted}},
      {PlannerMode::kCrawl, {kAccepted, kAccepted, kAccepted, kRejected}},
      {PlannerMode::kStopping, {kIgnored, kAccepted, kIgnored, kRejected}},
      {PlannerMode::kSitDown, {kRejected, kRejected, kIgnored, kIgnored}},
      {PlannerMode::kHalted, {kRejected, kRejected, kRejected, kRejected}},
  }};
  const terrain::Terrain terrain = flat_ground();
  Loop loop(model_, spec_, flat_ground(), config(), &terrain);
  loop.stand_nominal(loop.planner.config().com_height_m);
  std::array<bool, 7> seen{};
  const auto check_mode = [&] {
    const PlannerMode mode = loop.planner.mode();
    auto& row = table[static_cast<std::size_t>(mode)];
    if (seen[static_cast<std::size_t>(mode)]) return;
    seen[static_cast<std::size_t>(mode)] = true;
    const std::array<OperatorAction, 4> actions{OperatorAction::kStand, OperatorAction::kCrawl, OperatorAction::kStop,
                                                OperatorAction::kSitDown};
    for (std::size_t a = 0; a < 4; ++a) {
      CrawlPlanner copy = loop.planner;
      EXPECT_EQ(copy.submit(command(actions[a], kStep)), row.expected[a])
          << "mode " << to_string(mode) << ", action " << a;
    }
  };
  const auto run_to = [&](PlannerMode mode) {
    ASSERT_TRUE(loop.run_until([&] { return loop.planner.mode() == mode; }, 20000)) << to_string(mode);
    check_mode();
  };
  check_mode();  // kIdle
  EXPECT_EQ(loop.planner.submit(command(OperatorAction::kStand)), kAccepted);
  run_to(PlannerMode::kStandUp);
  run_to(PlannerMode::kStand);
  EXPECT_EQ(loop.planner.submit(command(OperatorAction::kCrawl, kStep)), kAccepted);
  run_to(PlannerMode::kCrawl);
  EXPECT_EQ(loop.planner.submit(command(OperatorAction::kStop)), kAccepted);
  run_to(PlannerMode::kStopping);
  run_to(PlannerMode::kStand);
  EXPECT_EQ(loop.planner.submit(command(OperatorAction::kSitDown)), kAccepted);
  run_to(PlannerMode::kSitDown);
  run_to(PlannerMode::kIdle);
  EXPECT_EQ(loop.status, PlannerStatus::kWaiting);
  EXPECT_TRUE(loop.ik_ok);
  // kHalted: the base state becomes unusable while standing.
  EXPECT_EQ(loop.planner.submit(command(OperatorAction::kStand)), kAccepted);
  run_to(PlannerMode::kStand);
  loop.robot.base().status = EstimatorStatus::kNotConverged;
  loop.planner.step(loop.robot.base(), loop.robot.hal(), loop.k++, loop.reference);
  EXPECT_EQ(loop.planner.mode(), PlannerMode::kHalted);
  EXPECT_EQ(loop.planner.halt_reason(), HaltReason::kStateLost);
  check_mode();
  for (std::size_t m = 0; m < seen.size(); ++m) EXPECT_TRUE(seen[m]) << to_string(static_cast<PlannerMode>(m));
}

TEST_F(CrawlPlannerTest, IdleWaitsForAUsableStateAndACommand) {
  const terrain::Terrain terrain = flat_ground();
  Loop loop(model_, spec_, flat_ground(), config(), &terrain);
  loop.stand_nominal(loop.planner.config().com_height_m);
  for (int k = 0; k < 10; ++k) loop.tick();
  EXPECT_EQ(loop.planner.mode(), PlannerMode::kIdle) << "no command yet";
  EXPECT_EQ(loop.status, PlannerStatus::kWaiting);
  loop.robot.base().status = EstimatorStatus::kNotConverged;
  EXPECT_EQ(loop.planner.submit(command(OperatorAction::kCrawl, kStep)), CommandStatus::kAccepted);
  loop.planner.step(loop.robot.base(), loop.robot.hal(), loop.k++, loop.reference);
  EXPECT_EQ(loop.planner.mode(), PlannerMode::kIdle) << "the estimator has not converged";
  loop.robot.base().status = EstimatorStatus::kOk;
  // The pending crawl: stand up at once, then crawl without another command.
  loop.tick();
  EXPECT_EQ(loop.planner.mode(), PlannerMode::kStandUp);
  ASSERT_TRUE(loop.run_until([&] { return loop.planner.mode() == PlannerMode::kCrawl; }, 5000));
}

TEST_F(CrawlPlannerTest, StopFinishesTheStepThenStands) {
  const terrain::Terrain terrain = flat_ground();
  Loop loop(model_, spec_, flat_ground(), config(), &terrain);
  loop.stand_nominal(loop.planner.config().com_height_m);
  loop.planner.submit(command(OperatorAction::kCrawl, kStep));
  // Into the second step's swing (LF).
  const std::size_t lf = static_cast<std::size_t>(index(Leg::LF));
  ASSERT_TRUE(loop.run_until([&] { return !loop.reference.stance[lf]; }, 20000));
  for (int k = 0; k < 100; ++k) loop.tick();
  EXPECT_EQ(loop.planner.submit(command(OperatorAction::kStop)), CommandStatus::kAccepted);
  loop.tick();
  EXPECT_EQ(loop.reference.mode, PlannerMode::kStopping);
  EXPECT_FALSE(loop.reference.stance[lf]) << "the swing goes on";
  const std::size_t before = loop.history.size();
  ASSERT_TRUE(loop.run_until([&] { return loop.planner.mode() == PlannerMode::kStand; }, 20000));
  EXPECT_EQ(loop.planner.steps_completed(), 2u) << "LF finished its step, RH did not start one";
  for (std::size_t k = before; k < loop.history.size(); ++k) {
    if (loop.history[k].stance[lf]) {
      EXPECT_EQ(stance_count(loop.history[k]), 4);
    }
  }
  // Standing over the centre of the four feet, at rest, level.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : loop.reference.p_WF) centre += 0.25 * p.head<2>();
  EXPECT_LT((loop.reference.p_WC.head<2>() - centre).norm(), 1e-9);
  EXPECT_EQ(loop.reference.v_WC.norm(), 0.0);
  const RunChecks c = analyse(loop.history, 1.0 / loop.planner.config().rate_hz);
  EXPECT_LT(c.max_com_acceleration_jump, 30.0 / loop.planner.config().rate_hz);
}

TEST_F(CrawlPlannerTest, ScenarioDistanceStopsTheCrawlOnce) {
  CrawlConfig c = config();
  c.stop_after_distance_m = 0.1;
  const terrain::Terrain terrain = flat_ground();
  Loop loop(model_, spec_, flat_ground(), c, &terrain);
  loop.stand_nominal(c.com_height_m);
  loop.planner.submit(command(OperatorAction::kCrawl, kStep));
  ASSERT_TRUE(loop.run_until([&] { return loop.planner.mode() == PlannerMode::kStopping; }, 40000));
  ASSERT_TRUE(loop.run_until([&] { return loop.planner.mode() == PlannerMode::kStand; }, 20000));
  EXPECT_GE(loop.planner.distance_travelled(), c.stop_after_distance_m);
  for (int k = 0; k < 1000; ++k) loop.tick();
  EXPECT_EQ(loop.planner.mode(), PlannerMode::kStand) << "the crawl command does not restart it";
  EXPECT_EQ(loop.planner.submit(command(OperatorAction::kCrawl, kStep)), CommandStatus::kAccepted);
  loop.tick();
  EXPECT_EQ(loop.planner.mode(), PlannerMode::kCrawl) << "a new crawl command does";
}

TEST_F(CrawlPlannerTest, StandsUpFromRestAndSitsDownWithTheFeetInPlace) {
  const terrain::Terrain terrain = flat_ground();
  const CrawlConfig c = config();
  Loop loop(model_, spec_, flat_ground(), c, &terrain);
  loop.stand_nominal(c.sit_com_height_m);
  const FootPositions feet = loop.robot.feet();
  loop.planner.submit(command(OperatorAction::kStand));
  ASSERT_TRUE(loop.run_until([&] { return loop.planner.mode() == PlannerMode::kStand; }, 5000));
  EXPECT_NEAR(loop.reference.p_WC.z(), kFootRadius + c.com_height_m, 1e-9);
  const double stand_up_ticks = c.stand_up_duration_s * c.rate_hz;
  EXPECT_NEAR(static_cast<double>(loop.history.size()), stand_up_ticks + 2, 2.0);
  loop.planner.submit(command(OperatorAction::kSitDown));
  ASSERT_TRUE(loop.run_until([&] { return loop.planner.mode() == PlannerMode::kIdle; }, 5000));
  EXPECT_NEAR(loop.history[loop.history.size() - 2].p_WC.z(), kFootRadius + c.sit_com_height_m, 1e-6);
  EXPECT_TRUE(loop.ik_ok);
  for (const PlannerReference& r : loop.history) {
    EXPECT_EQ(stance_count(r), 4);
    for (std::size_t i = 0; i < kNumLegs; ++i) ASSERT_LT((r.p_WF[i] - feet[i]).norm(), 1e-9) << "a foot moved";
  }
  const RunChecks checks = analyse(loop.history, 1.0 / c.rate_hz);
  EXPECT_LT(checks.max_com_acceleration_jump, 30.0 / c.rate_hz);
  EXPECT_LT(checks.max_com_velocity_fd_error, 1e-4);
}

// The HAL lowered the robot with LH in the air (its controller was lost mid-swing). Standing up
// must put LH down first, straight down, with the robot held still on the other three feet, and
// only then rise on four, LH's load ramping in.
TEST_F(CrawlPlannerTest, StandUpWithAFootInTheAirPutsItDownFirst) {
  const terrain::Terrain terrain = flat_ground();
  const CrawlConfig c = config();
  Loop loop(model_, spec_, flat_ground(), c, &terrain);
  const std::size_t lh = static_cast<std::size_t>(index(Leg::LH));
  FootPositions feet;
  for (const Leg leg : kLegs) {
    feet[static_cast<std::size_t>(index(leg))] =
        loop.robot.foot_on_terrain(is_front(leg) ? 0.3674 : -0.3674, is_left(leg) ? 0.3233 : -0.3233);
  }
  const double lift_m = 0.06;
  feet[lh].z() += lift_m;
  // The CoM inside the other three feet's triangle, as the crawl's swing left it.
  ASSERT_TRUE(loop.robot.stand(Eigen::Vector3d(0.06, -0.06, kFootRadius + 0.45), feet));
  ASSERT_EQ(loop.planner.submit(command(OperatorAction::kStand)), CommandStatus::kAccepted);
  loop.tick();
  ASSERT_EQ(loop.planner.mode(), PlannerMode::kStandUp);
  const PlannerReference start = loop.reference;
  EXPECT_FALSE(start.stance[lh]);
  EXPECT_EQ(stance_count(start), 3);
  std::uint64_t landed_tick = 0;
  ASSERT_TRUE(loop.run_until([&] { return loop.reference.stance[lh]; }, 5000)) << "LH never landed";
  landed_tick = loop.k - 1;
  for (std::size_t k = 0; k + 1 < loop.history.size(); ++k) {
    const PlannerReference& r = loop.history[k];
    EXPECT_TRUE(r.p_WC.isApprox(start.p_WC)) << "the robot moved while a foot was in the air, tick " << k;
    EXPECT_NEAR((r.p_WF[lh] - feet[lh]).head<2>().norm(), 0.0, 1e-9) << "not straight down";
    EXPECT_LE(r.v_WF[lh].norm(), c.search_speed_m_s + 1e-9);
  }
  // The search speed bounds the time down.
  EXPECT_LE(static_cast<double>(landed_tick) / c.rate_hz,
            kMinJerkPeakRate * (lift_m + c.search_depth_m) / c.search_speed_m_s + 0.01);
  ASSERT_TRUE(loop.run_until([&] { return loop.planner.mode() == PlannerMode::kStand; }, 5000));
  EXPECT_NEAR(loop.reference.p_WC.z(), kFootRadius + c.com_height_m, 1e-6);
  EXPECT_NEAR(loop.reference.p_WF[lh].z(), kFootRadius, 2e-3) << "LH on the ground";
  EXPECT_EQ(stance_count(loop.reference), 4);
  EXPECT_TRUE(loop.ik_ok);
  // LH's load ramps in from the touch-down; no stance foot's load jumps.
  double max_step = 0.0;
  for (std::size_t k = landed_tick; k + 1 < loop.history.size(); ++k) {
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      max_step = std::max(max_step, std::abs(loop.history[k + 1].load_fraction[i] - loop.history[k].load_fraction[i]));
    }
  }
  EXPECT_LE(loop.history[landed_tick].load_fraction[lh], kMinLoadFraction + 1.875 / (c.rate_hz * c.load_duration_s));
  EXPECT_LE(max_step, 1.875 / (c.rate_hz * c.load_duration_s) + 1e-9);
  EXPECT_DOUBLE_EQ(loop.reference.load_fraction[lh], 1.0);
}

// ---- trunk orientation ---------------------------------------------------------------------------

TEST_F(CrawlPlannerTest, YawFollowsTheCommandAndTheTrunkStaysLevel) {
  const terrain::Terrain terrain = flat_ground();
  const CrawlConfig c = config();
  Loop loop(model_, spec_, flat_ground(), c, &terrain);
  loop.stand_nominal(c.com_height_m);
  const double yaw_rate = 0.02;
  loop.planner.submit(command(OperatorAction::kCrawl, kStep, yaw_rate));
  ASSERT_TRUE(loop.run_until([&] { return loop.planner.steps_completed() >= 4; }, 40000));
  const double cycle_s = 4 * (c.shift_duration_s + c.swing_duration_s);
  const Eigen::Matrix3d R = loop.reference.q_WB.toRotationMatrix();
  EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), yaw_rate * cycle_s, 1e-9);
  EXPECT_NEAR(R(2, 2), 1.0, 1e-12) << "level";
  const RunChecks checks = analyse(loop.history, 1.0 / c.rate_hz);
  expect_static_stability_and_smoothness(checks, c);
}

TEST_F(CrawlPlannerTest, FollowSlopeAlignsTheTrunkWithTheFootholds) {
  const terrain::Terrain incline({terrain::make_incline("slope", 15 * kDeg, 0.0, Eigen::Vector3d::Zero(), 0.7)});
  for (const bool follow : {false, true}) {
    CrawlConfig c = config();
    c.follow_slope = follow;
    Loop loop(model_, spec_, incline, c, &incline);
    loop.stand_nominal(c.com_height_m);
    loop.planner.submit(command(OperatorAction::kStand));
    ASSERT_TRUE(loop.run_until([&] { return loop.planner.mode() == PlannerMode::kStand; }, 5000));
    const Eigen::Vector3d z_B = loop.reference.q_WB * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(std::acos(z_B.z()) / kDeg, follow ? 15.0 : 0.0, 1e-6);
    EXPECT_LT(std::abs(z_B.y()), 1e-12) << "pitch only";
  }
}

// ---- per-tick hygiene and configuration ------------------------------------------------------------

TEST_F(CrawlPlannerTest, StepAndSubmitDoNotAllocate) {
  CrawlConfig c;  // at the HAL rate
  Loop loop(model_, spec_, vgroove(), c, nullptr);  // estimating: the plane fits run too
  loop.stand_nominal(c.com_height_m);
  std::size_t allocations = 0;
  const auto counted = [&](const OperatorCommand& cmd) {
    const groove::testing::AllocationCounter counter;
    loop.planner.submit(cmd);
    allocations += counter.count();
  };
  loop.after_step = [] {};
  std::uint64_t k = 0;
  const auto ticks = [&](int n) {
    for (int i = 0; i < n; ++i) {
      {
        const groove::testing::AllocationCounter counter;
        loop.status = loop.planner.step(loop.robot.base(), loop.robot.hal(), k, loop.reference);
        allocations += counter.count();
      }
      loop.robot.place(loop.reference);
      ++k;
    }
  };
  counted(command(OperatorAction::kCrawl, kStep));
  ticks(2000 + 4 * 2000 + 500);  // stand-up, one cycle, into the next
  counted(command(OperatorAction::kStop));
  ticks(5000);
  counted(command(OperatorAction::kSitDown));
  ticks(3000);
  EXPECT_EQ(loop.planner.mode(), PlannerMode::kIdle);
  EXPECT_GE(loop.planner.steps_completed(), 5u);
  EXPECT_EQ(allocations, 0u);
}

TEST_F(CrawlPlannerTest, BadConfigurationNamesTheField) {
  CrawlPlanner planner(model_, spec_);
  const auto expect_error = [&](const std::function<void(CrawlConfig&)>& edit, const std::string& field) {
    CrawlConfig c;
    edit(c);
    try {
      planner.configure(c);
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(field), std::string::npos) << error.what();
    }
  };
  expect_error([](CrawlConfig& c) { c.rate_hz = 0.0; }, "rate_hz");
  expect_error([](CrawlConfig& c) { c.step_height_m = -0.1; }, "step_height_m");
  expect_error([](CrawlConfig& c) { c.swing_duration_s = std::nan(""); }, "swing_duration_s");
  expect_error([](CrawlConfig& c) { c.stability_margin_m = -0.01; }, "stability_margin_m");
  expect_error([](CrawlConfig& c) { c.sit_com_height_m = 0.6; }, "sit_com_height_m");
  expect_error([](CrawlConfig& c) { c.early_contact_fraction = 1.0; }, "early_contact_fraction");
  expect_error([](CrawlConfig& c) { c.mu = 0.0; }, "mu");
  expect_error([](CrawlConfig& c) { c.plane_window = 2; }, "plane_window");
  expect_error([](CrawlConfig& c) { c.contact_probability_threshold = 1.5; }, "contact_probability_threshold");
  EXPECT_NO_THROW(planner.configure(CrawlConfig{}));
  EXPECT_GE(CrawlConfig{}.stability_margin_m, 0.04) << "the issue asks for a default of at least 4 cm";
}

}  // namespace
}  // namespace groove::planning
