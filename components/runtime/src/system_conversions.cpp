#include "conversion_checks.hpp"

namespace groove::runtime {

using detail::Checker;

void to_msg(ModeRequest in, msg::ModeRequest& out) { out.request(static_cast<msg::ModeRequestKind>(in)); }

ConversionResult from_msg(const msg::ModeRequest& in, ModeRequest& out) {
  Checker check;
  check.enum_value(static_cast<unsigned>(in.request()), 4, "request");
  if (!check.ok()) return check.result();
  out = static_cast<ModeRequest>(in.request());
  return {};
}

msg::ProcessState to_msg(ProcessState in) { return static_cast<msg::ProcessState>(in); }

}  // namespace groove::runtime
