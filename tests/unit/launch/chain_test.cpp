// The per-tick chain from declared ports: the V-groove launch's order, a lagged backward input that
// breaks no cycle, and the two launches that cannot run (an input nobody publishes, a lag-0 cycle).
#include "groove/launch/chain.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "groove/launch/launch_description.hpp"

namespace groove::launch {
namespace {

using ::testing::HasSubstr;

// The ports the V-groove launch's processes print, listed in another order than the chain's.
std::vector<NodePorts> vgroove() {
  return {parse_ports("wbc", "input hal/state lag 0 required\ninput estimator/state lag 0 required\n"
                             "input planner/reference lag 0 required\noutput wbc/command\noutput wbc/grf\n"),
          parse_ports("estimator", "input hal/state lag 0 required\ninput planner/reference lag 1 latest\n"
                                   "output estimator/state\n"),
          parse_ports("planner", "input hal/state lag 0 required\ninput estimator/state lag 0 required\n"
                                 "output planner/reference\n"),
          parse_ports("bridge", "input wbc/command lag 1 required\noutput hal/state\noutput sim/ground_truth\n")};
}

std::vector<std::string> names(const std::vector<NodePorts>& chain) {
  std::vector<std::string> out;
  for (const auto& node : chain) out.push_back(node.process);
  return out;
}

TEST(Chain, TheVGrooveLaunchRunsBridgeEstimatorPlannerWbc) {
  const auto chain = order_chain(vgroove());
  EXPECT_EQ(names(chain), (std::vector<std::string>{"bridge", "estimator", "planner", "wbc"}));
  const std::string text = describe_chain(chain);
  EXPECT_THAT(text, HasSubstr("estimator  <- hal/state k, planner/reference k-1 (or without it)  -> estimator/state k"));
  EXPECT_THAT(text, HasSubstr("1. bridge"));
}

TEST(Chain, AnInputNobodyPublishesIsRefused) {
  auto nodes = vgroove();
  nodes.erase(nodes.begin() + 2);  // no planner: nobody publishes planner/reference
  try {
    order_chain(nodes);
    FAIL() << "accepted";
  } catch (const LaunchError& error) {
    EXPECT_THAT(error.what(), HasSubstr("input planner/reference of wbc: no process of the launch publishes it"));
  }
}

TEST(Chain, ACycleWithoutALagIsRefusedWithItsPath) {
  auto nodes = vgroove();
  nodes[1].inputs[1].lag = 0;  // the estimator waiting for the planner's reference of the same tick
  try {
    order_chain(nodes);
    FAIL() << "accepted";
  } catch (const LaunchError& error) {
    EXPECT_THAT(error.what(), HasSubstr("a cycle of lag-0 inputs"));
    EXPECT_THAT(error.what(), HasSubstr("estimator -> planner -> estimator"));
  }
}

TEST(Chain, MalformedPortLinesNameTheProcessAndTheLine) {
  EXPECT_THROW(parse_ports("wbc", "input hal/state lag zero required\n"), LaunchError);
  EXPECT_THROW(parse_ports("wbc", "input hal/state lag 0 sometimes\n"), LaunchError);
  EXPECT_THROW(parse_ports("wbc", "inputs hal/state\n"), LaunchError);
  EXPECT_THROW(parse_ports("wbc", ""), LaunchError);
  try {
    parse_ports("wbc", "output\n");
  } catch (const LaunchError& error) {
    EXPECT_THAT(error.what(), HasSubstr("wbc --print-ports: cannot read the line 'output'"));
  }
}

}  // namespace
}  // namespace groove::launch
