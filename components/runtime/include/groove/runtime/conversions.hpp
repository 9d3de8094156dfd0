#pragma once
// IDL messages <-> the components' plain types (components/types). This is the only place where
// the two meet. to_msg() copies (the caller sets header.stamp_ns; Publisher sets source and
// sequence number). from_msg() validates everything a component relies on, because a message may
// come from any participant on the domain: a NaN or Inf anywhere, a quaternion far from unit
// length, a negative gain, a probability outside [0, 1] or an enum value the IDL does not define
// is rejected with a status naming the field, and `out` is left unchanged. No allocation, no
// exceptions: these run on the control path.

#include <groove/msg/control.h>
#include <groove/msg/estimation.h>
#include <groove/msg/hal.h>
#include <groove/msg/operator.h>
#include <groove/msg/planning.h>
#include <groove/msg/sim.h>
#include <groove/msg/system.h>

#include "groove/types/hal.hpp"
#include "groove/types/state.hpp"

namespace groove::runtime {

enum class ConversionStatus { kOk, kNonFinite, kOutOfRange, kUnknownEnum };

struct ConversionResult {
  ConversionStatus status = ConversionStatus::kOk;
  const char* field = "";  // static string naming the first offending field
  bool ok() const { return status == ConversionStatus::kOk; }
};

const char* to_string(ConversionStatus status);

// hal family: hal/state, hal/status
void to_msg(const HalState& in, msg::HalState& out);
ConversionResult from_msg(const msg::HalState& in, HalState& out);
void to_msg(const HalStatus& in, msg::HalStatus& out);
ConversionResult from_msg(const msg::HalStatus& in, HalStatus& out);

// control family: wbc/command, wbc/grf
void to_msg(const JointCommand& in, msg::WbcCommand& out);
ConversionResult from_msg(const msg::WbcCommand& in, JointCommand& out);
void to_msg(const GrfReport& in, msg::WbcGrf& out);
ConversionResult from_msg(const msg::WbcGrf& in, GrfReport& out);

// estimation family: estimator/state
void to_msg(const BaseState& in, msg::EstimatorState& out);
ConversionResult from_msg(const msg::EstimatorState& in, BaseState& out);

// planning family: planner/reference
void to_msg(const PlannerReference& in, msg::PlannerReference& out);
ConversionResult from_msg(const msg::PlannerReference& in, PlannerReference& out);

// operator family: operator/command
void to_msg(const OperatorCommand& in, msg::OperatorCommand& out);
ConversionResult from_msg(const msg::OperatorCommand& in, OperatorCommand& out);

// system family: system/mode (heartbeats carry no component data and are filled by the shell)
void to_msg(ModeRequest in, msg::ModeRequest& out);
ConversionResult from_msg(const msg::ModeRequest& in, ModeRequest& out);
msg::ProcessState to_msg(ProcessState in);

// sim family: sim/ground_truth, sim/disturbance
void to_msg(const GroundTruth& in, msg::GroundTruth& out);
ConversionResult from_msg(const msg::GroundTruth& in, GroundTruth& out);
void to_msg(const Disturbance& in, msg::Disturbance& out);
ConversionResult from_msg(const msg::Disturbance& in, Disturbance& out);

}  // namespace groove::runtime
