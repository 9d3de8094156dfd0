#include "groove/launch/launch_description.hpp"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace groove::launch {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& text) {
  try {
    parse_launch_text(text, "t.yaml", "/tmp");
  } catch (const LaunchError& error) {
    return error.what();
  }
  return "no error";
}

TEST(LaunchDescription, ParsesProcessesInOrderWithDefaults) {
  const auto d = parse_launch_text(
      "launch: {name: demo, dds_profile: groove_shm, stop_grace_s: 2}\n"
      "processes:\n"
      "  - {name: bridge, executable: groove-bridge, arguments: [--driver, sim], host: loco, ends_launch: true}\n"
      "  - {name: recorder, executable: groove-topic, required: false, ready: started, environment: {A: b}}\n"
      "after:\n"
      "  - {name: report, executable: groove-report}\n",
      "t.yaml", "/tmp");
  EXPECT_EQ(d.name, "demo");
  EXPECT_EQ(d.dds_profile, "groove_shm");
  EXPECT_DOUBLE_EQ(d.stop_grace_s, 2.0);
  ASSERT_EQ(d.processes.size(), 2U);
  EXPECT_EQ(d.processes[0].name, "bridge");
  EXPECT_EQ(d.processes[0].arguments, (std::vector<std::string>{"--driver", "sim"}));
  EXPECT_TRUE(d.processes[0].required);
  EXPECT_TRUE(d.processes[0].ends_launch);
  EXPECT_EQ(d.processes[0].ready, ReadyCondition::kHeartbeat);
  EXPECT_FALSE(d.processes[1].required);
  EXPECT_EQ(d.processes[1].ready, ReadyCondition::kStarted);
  EXPECT_EQ(d.processes[1].environment.at("A"), "b");
  EXPECT_EQ(d.hosts(), (std::vector<std::string>{"loco"}));
  ASSERT_EQ(d.after.size(), 1U);
}

TEST(LaunchDescription, ErrorsNameKeyAndValue) {
  EXPECT_EQ(error_of("processes: [{name: a, executable: x}]\n"), "t.yaml:1: key 'launch': missing (required)");
  EXPECT_EQ(error_of("launch: {name: n}\nprocesses: [{name: a, executable: x, requird: true}]\n"),
            "t.yaml:2: key 'processes[0].requird': unknown key");
  EXPECT_EQ(error_of("launch: {name: n}\nprocesses: [{name: a, executable: x, required: maybe}]\n"),
            "t.yaml:2: key 'processes[0](a).required': value 'maybe' is not a boolean (true or false)");
  EXPECT_EQ(error_of("launch: {name: n}\nprocesses: [{name: a, executable: x, ready: soon}]\n"),
            "t.yaml:2: key 'processes[0](a).ready': value 'soon' is not one of: heartbeat, started");
  EXPECT_EQ(error_of("launch: {name: n}\nprocesses: [{name: a, executable: x}, {name: a, executable: y}]\n"),
            "t.yaml: key 'processes': process name 'a' used twice");
  EXPECT_EQ(error_of("launch: {name: n}\nprocesses: [{name: Bad Name, executable: x}]\n"),
            "t.yaml:2: key 'processes[0].name': value 'Bad Name' is not a name of [a-z0-9_-]");
  EXPECT_EQ(error_of("launch: {name: n}\nprocesses: []\n"), "t.yaml:2: key 'processes': value '[]' is not a non-empty list");
  EXPECT_THAT(error_of("launch: {name: n}\nprocesses: [{name: a, executable: x, config: nothere.yaml}]\n"),
              HasSubstr("file '/tmp/nothere.yaml' does not exist"));
  EXPECT_THAT(error_of("launch: [\n"), HasSubstr("YAML syntax error"));
  EXPECT_EQ(error_of("launch: {name: n, stop_grace_s: -1}\nprocesses: [{name: a, executable: x}]\n"),
            "t.yaml:1: key 'launch.stop_grace_s': value -1 is outside (0, 1e+06]");
  EXPECT_EQ(error_of("launch: {name: n}\nprocesses: [{name: a, executable: x, realtime_priority: 100}]\n"),
            "t.yaml:2: key 'processes[0](a).realtime_priority': value 100 is outside [1, 99]");
  EXPECT_EQ(error_of("launch: {name: n}\nprocesses: [{name: a, executable: x, realtime_priority: 1.5}]\n"),
            "t.yaml:2: key 'processes[0](a).realtime_priority': value '1.5' is not an integer in [1, 99]");
}

TEST(LaunchDescription, RealtimePriorityDefaultsToTheDefaultScheduler) {
  const auto d = parse_launch_text(
      "launch: {name: n}\nprocesses: [{name: a, executable: x, realtime_priority: 80}, {name: b, executable: y}]\n",
      "t.yaml", "/tmp");
  EXPECT_EQ(d.processes[0].realtime_priority, 80);
  EXPECT_EQ(d.processes[1].realtime_priority, 0);
}

TEST(LaunchDescription, SubstitutesKnownVariablesOnly) {
  const std::map<std::string, std::string> variables{{"out", "/runs/1"}, {"host", "loco"}};
  EXPECT_EQ(substitute({"-o", "${out}/rec.mcap", "${host}-${host}"}, variables, "p"),
            (std::vector<std::string>{"-o", "/runs/1/rec.mcap", "loco-loco"}));
  EXPECT_THROW(substitute({"${nope}"}, variables, "p"), LaunchError);
  EXPECT_THROW(substitute({"${out"}, variables, "p"), LaunchError);
}

TEST(LaunchDescription, OverridesGoToTheProcessesThatHaveTheKey) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "launch_overrides";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "a.yaml") << "terrain:\n  mu: 0.7\nshared: 1\n";
  std::ofstream(dir / "b.yaml") << "planner:\n  step_length: 0.1\nshared: 2\n";
  const auto d = parse_launch_text(
      "launch: {name: n}\nprocesses:\n  - {name: a, executable: x, config: a.yaml}\n"
      "  - {name: b, executable: y, config: b.yaml}\n",
      "t.yaml", dir.string());
  const auto per_process = resolve_overrides(d, {"terrain.mu=0.6", "shared=3", "planner.step_length=0.12"});
  EXPECT_EQ(per_process.at("a"), (std::vector<std::string>{"terrain.mu=0.6", "shared=3"}));
  EXPECT_EQ(per_process.at("b"), (std::vector<std::string>{"shared=3", "planner.step_length=0.12"}));
  EXPECT_THROW(resolve_overrides(d, {"terrain.muu=1"}), LaunchError);
  EXPECT_THROW(resolve_overrides(d, {"novalue"}), LaunchError);
}

TEST(LaunchDescription, LeavesOutNamedProcessesButNotTheOneThatEndsTheLaunch) {
  const std::string text =
      "launch: {name: n}\n"
      "processes:\n"
      "  - {name: recorder, executable: groove-topic}\n"
      "  - {name: scenario, executable: groove-scenario, ends_launch: true}\n"
      "after:\n"
      "  - {name: report, executable: groove-report}\n";
  auto d = parse_launch_text(text, "t.yaml", "/tmp");
  leave_out(d, {"recorder", "report"});
  ASSERT_EQ(d.processes.size(), 1U);
  EXPECT_EQ(d.processes[0].name, "scenario");
  EXPECT_TRUE(d.after.empty());

  auto again = parse_launch_text(text, "t.yaml", "/tmp");
  try {
    leave_out(again, {"recordr"});
    FAIL() << "an unknown name was accepted";
  } catch (const LaunchError& error) {
    EXPECT_STREQ(error.what(), "t.yaml: --without recordr: the launch has no process 'recordr' (it has: recorder, scenario, report)");
  }
  try {
    leave_out(again, {"scenario"});
    FAIL() << "the process that ends the launch was left out";
  } catch (const LaunchError& error) {
    EXPECT_THAT(error.what(), HasSubstr("--without scenario: the process ends the launch (ends_launch)"));
  }
}

}  // namespace
}  // namespace groove::launch
