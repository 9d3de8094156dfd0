#pragma once
// The deterministic content of every exchanged sample, so each side can check what it received
// field by field against what the other side must have sent.

#include <cstdint>

#include <groove/msg/control.h>
#include <groove/msg/hal.h>

namespace groove::exchange {

msg::HalState make_state(std::uint64_t tick);
msg::WbcCommand make_command(std::uint64_t tick);

// Name of the first field that differs, or nullptr when every field (header included, apart
// from the writer-filled source and sequence number, checked separately) is exactly equal.
const char* first_difference(const msg::HalState& a, const msg::HalState& b);
const char* first_difference(const msg::WbcCommand& a, const msg::WbcCommand& b);

}  // namespace groove::exchange
