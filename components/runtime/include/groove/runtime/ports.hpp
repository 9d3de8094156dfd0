#pragma once
// What a process of the per-tick chain declares about itself: its inputs (topic, lag, kind) and
// outputs. The ticked components' shell (ticked_node.hpp) runs on the inputs; `EXE --print-ports`
// prints both, and groove-launch --print-chain orders a launch's processes by them
// (components/launch/include/groove/launch/chain.hpp).

#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <string_view>

namespace groove::runtime {

enum class InputKind : std::uint8_t {
  kRequired,  // after the input timeout a tick without it is skipped (no answer)
  kLatest,    // after the input timeout a tick without it is answered without it
};

struct InputDecl {
  std::string_view topic;
  std::uint64_t lag = 0;  // 0: the sample of tick k; 1: tick k-1 is enough (it flows backwards in the chain)
  InputKind kind = InputKind::kRequired;
};

// Writes a node's declaration, one line each: `input TOPIC lag N required|latest`, `output TOPIC`.
void print_ports(std::FILE* out, std::initializer_list<InputDecl> inputs, std::initializer_list<std::string_view> outputs);

}  // namespace groove::runtime
