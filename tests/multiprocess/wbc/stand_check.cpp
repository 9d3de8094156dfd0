// The Step 5 stand test's test-side process: plays the planner with a constant stand reference
// (the CoM and base orientation the robot starts with: level on flat ground and in the groove,
// pitched on an incline by the bridge's start pose; all four feet in stance, each foot's contact
// normal from the terrain file, the controller's μ), activates the bridge, optionally pushes the
// base, and judges the run from sim/ground_truth and wbc/grf:
//   CoM error, base orientation error (after the settle time, and at the end after a push),
//   stance-foot slip (foot travel since the settle time), the share of desired GRFs inside the
//   controller's pyramids, NaN anywhere. Prints one JSON line; exits 0 when every limit holds.

#include <chrono>
#include <cmath>
#include <cstdio>

#include "groove/runtime/command_line.hpp"
#include "groove/runtime/conversions.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/pubsub.hpp"
#include "groove/runtime/shutdown.hpp"
#include "groove/terrain/terrain_yaml.hpp"

namespace {

using namespace groove;
using namespace std::chrono_literals;

constexpr double kFootRadius = 0.02175;

double number(const runtime::CommandLine& cl, const char* name, double fallback) {
  const auto value = cl.value(name);
  return value ? std::stod(*value) : fallback;
}

int stand_main(const runtime::CommandLine& cl) {
  const auto terrain_file = cl.value("terrain");
  if (!terrain_file) throw runtime::UsageError("--terrain FILE is required");
  const terrain::Terrain terrain = terrain::load_terrain_file(*terrain_file);
  const double duration_s = number(cl, "duration-s", 10.0);
  const double settle_s = number(cl, "settle-s", 1.0);
  const double mu = number(cl, "mu", 0.5);
  const double push_at_s = number(cl, "push-at-s", -1.0);
  const double push_N = number(cl, "push-N", 100.0);
  const double push_s = number(cl, "push-duration-s", 0.2);
  const double rate_hz = number(cl, "rate", 1000.0);
  const double max_com_error = number(cl, "max-com-error-m", 0.01);
  const double max_orientation_error = number(cl, "max-orientation-error-deg", 1.0) * M_PI / 180.0;
  const double max_slip = number(cl, "max-slip-m", 0.001);

  runtime::Participant participant(cl.dds_options(), "stand-check");
  runtime::Subscriber<msg::GroundTruth> truth_reader(participant, runtime::topics::kGroundTruth);
  runtime::Subscriber<msg::WbcGrf> grf_reader(participant, runtime::topics::kWbcGrf);
  runtime::Publisher<msg::PlannerReference> reference_writer(participant, runtime::topics::kPlannerReference);
  runtime::Publisher<msg::ModeRequest> mode_writer(participant, runtime::topics::kSystemMode);
  runtime::Publisher<msg::Disturbance> push_writer(participant, runtime::topics::kDisturbance);
  if (!truth_reader.wait_for_publishers(1, 30s) || !reference_writer.wait_for_subscribers(1, 30s) ||
      !mode_writer.wait_for_subscribers(1, 30s)) {
    throw std::runtime_error("bridge or wbc not discovered");
  }

  msg::GroundTruth truth_msg;
  msg::WbcGrf grf_msg;
  msg::PlannerReference reference_msg;
  GroundTruth truth;
  GrfReport grf;
  PlannerReference reference;
  reference.mode = PlannerMode::kStand;
  reference.stance = {true, true, true, true};
  bool started = false, activated = false, pushed = false;
  std::uint64_t first_tick = 0;
  FootPositions anchor = zero_per_foot();
  double push_peak_com_error = 0.0;
  double com_error = 0.0, orientation_error = 0.0, slip = 0.0, final_com_error = 0.0, final_orientation_error = 0.0;
  std::uint64_t grf_samples = 0, grf_inside = 0;
  bool finite = true;
  const auto ticks = static_cast<std::uint64_t>(duration_s * rate_hz);
  std::uint64_t last_tick = 0;

  while (!runtime::shutdown_requested()) {
    truth_reader.wait(50ms);
    while (grf_reader.take(grf_msg)) {
      if (!runtime::from_msg(grf_msg, grf).ok()) {
        finite = false;
        continue;
      }
      if (grf.tick < first_tick + static_cast<std::uint64_t>(settle_s * rate_hz) || grf.qp_status == QpStatus::kNotSolved) {
        continue;
      }
      for (std::size_t i = 0; i < kNumLegs; ++i) {
        if (!grf.stance[i]) continue;
        ++grf_samples;
        if (grf.friction_margin_N[i] >= -1e-6) ++grf_inside;
      }
    }
    while (truth_reader.take(truth_msg)) {
      if (!runtime::from_msg(truth_msg, truth).ok()) {
        finite = false;
        continue;
      }
      if (!started) {
        started = true;
        first_tick = truth.tick;
        reference.p_WC = truth.p_WC;
        reference.q_WB = truth.q_WB;
        for (std::size_t i = 0; i < kNumLegs; ++i) {
          terrain::SphereContacts contacts;
          // The bridge's start pose puts every foot on the terrain; 1 mm leaves room for the
          // ticks that may pass before this process sees its first sample.
          terrain.contacts(truth.p_WF[i], kFootRadius + 0.001, contacts);
          if (contacts.count == 0) throw std::runtime_error("foot " + std::to_string(i) + " is not on the terrain at start");
          reference.n_W[i] = contacts.contacts[0].n_W;
          reference.mu[i] = mu;
          reference.p_WF[i] = truth.p_WF[i];
        }
      }
      const double t = static_cast<double>(truth.tick - first_tick) / rate_hz;
      reference.tick = truth.tick;
      runtime::to_msg(reference, reference_msg);
      reference_writer.publish(reference_msg);
      if (!activated) {
        msg::ModeRequest request;
        runtime::to_msg(ModeRequest::kActivate, request);
        request.requester("stand-check");
        mode_writer.publish(request);
        activated = true;
      }
      if (push_at_s >= 0.0 && !pushed && t >= push_at_s) {
        Disturbance push;
        std::snprintf(push.body.data(), push.body.size(), "%s", "trunk");
        push.force_W = {0.0, push_N, 0.0};
        push.duration_s = push_s;
        msg::Disturbance push_msg;
        runtime::to_msg(push, push_msg);
        push_writer.publish(push_msg);
        pushed = true;
        GROOVE_LOG_INFO("t = %.3f s: %.0f N lateral push for %.2f s", t, push_N, push_s);
      }
      const double e_com = (truth.p_WC - reference.p_WC).norm();
      const double e_rot = Eigen::AngleAxisd(reference.q_WB.toRotationMatrix() * truth.q_WB.toRotationMatrix().transpose()).angle();
      if (t >= settle_s) {
        if (t - settle_s < 0.5 / rate_hz) anchor = truth.p_WF;
        const bool in_push = push_at_s >= 0.0 && t >= push_at_s && t < push_at_s + 2.0;
        if (in_push) push_peak_com_error = std::max(push_peak_com_error, e_com);
        if (!in_push) {
          com_error = std::max(com_error, e_com);
          orientation_error = std::max(orientation_error, e_rot);
        }
        if (push_at_s < 0.0) {
          for (std::size_t i = 0; i < kNumLegs; ++i) slip = std::max(slip, (truth.p_WF[i] - anchor[i]).norm());
        }
      }
      final_com_error = e_com;
      final_orientation_error = e_rot;
      last_tick = truth.tick;
    }
    if (started && last_tick - first_tick >= ticks) break;
  }
  GROOVE_LOG_INFO("CoM reference (%.4f, %.4f, %.4f), final (%.4f, %.4f, %.4f); desired wrench z %.1f N, achieved %.1f N",
                  reference.p_WC.x(), reference.p_WC.y(), reference.p_WC.z(), truth.p_WC.x(), truth.p_WC.y(),
                  truth.p_WC.z(), grf.desired_wrench[2], grf.achieved_wrench[2]);
  const double inside = grf_samples > 0 ? 100.0 * static_cast<double>(grf_inside) / static_cast<double>(grf_samples) : 0.0;
  std::printf("{\"com_error_m\": %.6f, \"orientation_error_deg\": %.4f, \"slip_m\": %.3e, \"grf_inside_percent\": %.3f, "
              "\"grf_samples\": %llu, \"push_peak_com_error_m\": %.6f, \"final_com_error_m\": %.6f, \"final_orientation_error_deg\": %.4f, \"finite\": %s}\n",
              com_error, orientation_error * 180.0 / M_PI, slip, inside, static_cast<unsigned long long>(grf_samples),
              push_peak_com_error, final_com_error, final_orientation_error * 180.0 / M_PI, finite ? "true" : "false");
  std::fflush(stdout);
  bool ok = finite && grf_samples > 0 && inside == 100.0 && com_error < max_com_error &&
            orientation_error < max_orientation_error && final_com_error < max_com_error &&
            final_orientation_error < max_orientation_error;
  if (push_at_s < 0.0) ok = ok && slip < max_slip;
  if (!ok) GROOVE_LOG_ERROR("stand check failed");
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  using groove::runtime::OptionKind;
  return groove::runtime::run_main(
      "stand-check", argc, argv, "stand-check --terrain FILE [--duration-s S] [--push-at-s S] ...",
      {{"terrain", OptionKind::kValue, "terrain YAML the bridge simulates (for the contact normals)"},
       {"duration-s", OptionKind::kValue, "sim time to stand (10)"},
       {"settle-s", OptionKind::kValue, "sim time before the limits apply (1)"},
       {"mu", OptionKind::kValue, "friction coefficient the controller respects (0.5)"},
       {"rate", OptionKind::kValue, "HAL rate of the bridge, Hz (1000)"},
       {"push-at-s", OptionKind::kValue, "push the base at this sim time (none)"},
       {"push-N", OptionKind::kValue, "lateral push force (100)"},
       {"push-duration-s", OptionKind::kValue, "push duration (0.2)"},
       {"max-com-error-m", OptionKind::kValue, "limit (0.01)"},
       {"max-orientation-error-deg", OptionKind::kValue, "limit (1)"},
       {"max-slip-m", OptionKind::kValue, "limit (0.001)"}},
      stand_main);
}
