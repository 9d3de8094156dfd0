#include "groove/launch/chain.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "groove/launch/launch_description.hpp"

namespace groove::launch {

NodePorts parse_ports(const std::string& process, const std::string& text) {
  NodePorts node;
  node.process = process;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    std::istringstream words(line);
    std::string kind, topic, lag_word, mode, extra;
    words >> kind >> topic;
    const auto bad = [&] { return LaunchError(process + " --print-ports: cannot read the line '" + line + "'"); };
    if (kind == "output" && !topic.empty() && !(words >> extra)) {
      node.outputs.push_back(topic);
    } else if (kind == "input" && !topic.empty()) {
      PortInput input;
      input.topic = topic;
      if (!(words >> lag_word >> input.lag >> mode) || lag_word != "lag" || (mode != "required" && mode != "latest") ||
          (words >> extra)) {
        throw bad();
      }
      input.latest = mode == "latest";
      node.inputs.push_back(input);
    } else {
      throw bad();
    }
  }
  if (node.inputs.empty() && node.outputs.empty()) throw LaunchError(process + " --print-ports: no port declared");
  return node;
}

std::vector<NodePorts> order_chain(const std::vector<NodePorts>& nodes) {
  std::map<std::string, std::vector<std::size_t>> publishers;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    for (const auto& topic : nodes[i].outputs) publishers[topic].push_back(i);
  }
  // Lag-0 edges: producer before consumer.
  std::vector<std::vector<std::size_t>> before(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    for (const auto& input : nodes[i].inputs) {
      const auto it = publishers.find(input.topic);
      if (it == publishers.end()) {
        throw LaunchError("input " + input.topic + " of " + nodes[i].process + ": no process of the launch publishes it");
      }
      if (input.lag > 0) continue;
      for (const std::size_t producer : it->second) {
        if (producer != i) before[i].push_back(producer);
      }
    }
  }
  // Depth-first, in launch order: a node is placed after everything it waits for within the tick.
  enum class Mark { kNone, kVisiting, kDone };
  std::vector<Mark> marks(nodes.size(), Mark::kNone);
  std::vector<std::size_t> path, order;
  const auto visit = [&](auto&& self, std::size_t i) -> void {
    if (marks[i] == Mark::kDone) return;
    if (marks[i] == Mark::kVisiting) {
      std::string cycle;
      for (auto it = std::find(path.begin(), path.end(), i); it != path.end(); ++it) cycle += nodes[*it].process + " -> ";
      throw LaunchError("a cycle of lag-0 inputs (each waits for the other within one tick): " + cycle +
                        nodes[i].process);
    }
    marks[i] = Mark::kVisiting;
    path.push_back(i);
    for (const std::size_t producer : before[i]) self(self, producer);
    path.pop_back();
    marks[i] = Mark::kDone;
    order.push_back(i);
  };
  for (std::size_t i = 0; i < nodes.size(); ++i) visit(visit, i);
  std::vector<NodePorts> chain;
  for (const std::size_t i : order) chain.push_back(nodes[i]);
  return chain;
}

std::string describe_chain(const std::vector<NodePorts>& chain) {
  std::size_t width = 0;
  for (const auto& node : chain) width = std::max(width, node.process.size());
  std::string text;
  for (std::size_t n = 0; n < chain.size(); ++n) {
    const NodePorts& node = chain[n];
    std::string inputs, outputs;
    for (const auto& input : node.inputs) {
      inputs += (inputs.empty() ? "" : ", ") + input.topic + (input.lag == 0 ? " k" : " k-" + std::to_string(input.lag)) +
                (input.latest ? " (or without it)" : "");
    }
    for (const auto& output : node.outputs) outputs += (outputs.empty() ? "" : ", ") + output;
    text += "  " + std::to_string(n + 1) + ". " + node.process + std::string(width - node.process.size(), ' ') +
            "  <- " + (inputs.empty() ? "nothing" : inputs) + "  -> " + outputs + " k\n";
  }
  return text;
}

}  // namespace groove::launch
