#pragma once
// The per-tick chain of a launch, from the ports each ticked process declares (`EXE ...
// --print-ports`: `input TOPIC lag N required|latest` and `output TOPIC` lines; ticked_node.hpp).
// Ordered so that every lag-0 input of a process is published by a process before it; a launch
// whose chain cannot run is refused: an input that no process of the launch publishes, or a cycle
// of lag-0 inputs (each would wait for the other within the same tick: a deadlock in lockstep).
// Processes that declare no ports (recorders, judges, tools) watch the chain and are not part of it.

#include <cstdint>
#include <string>
#include <vector>

namespace groove::launch {

struct PortInput {
  std::string topic;
  std::uint64_t lag = 0;
  bool latest = false;  // answered without it after the input timeout
};

struct NodePorts {
  std::string process;
  std::vector<PortInput> inputs;
  std::vector<std::string> outputs;
};

// Parses `--print-ports` output. Throws LaunchError naming the process and the line.
NodePorts parse_ports(const std::string& process, const std::string& text);

// The nodes in chain order (ties: launch order). Throws LaunchError: "input TOPIC of PROCESS: no
// process of the launch publishes it" / "a cycle of lag-0 inputs: a -> b -> a".
std::vector<NodePorts> order_chain(const std::vector<NodePorts>& nodes);

// One line per node: "  k. process  <- inputs (with their tick)  -> outputs".
std::string describe_chain(const std::vector<NodePorts>& chain);

}  // namespace groove::launch
