#include "groove/launch/sweep.hpp"

#include <algorithm>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "groove/launch/sweep_result.hpp"

namespace groove::launch {
namespace {

using ::testing::HasSubstr;

// Sweep files here name the shipped launch relative to its folder.
const std::string kLaunchDir = std::string(GROOVE_SOURCE_DIR) + "/deploy/launch";

SweepDescription parse(const std::string& body) {
  return parse_sweep_text("sweep:\n  name: t\n  launch: vgroove.yaml\n" + body, "s.yaml", kLaunchDir);
}

std::string parse_sweep_text_error(const std::string& text) {
  try {
    parse_sweep_text(text, "s.yaml", kLaunchDir);
  } catch (const LaunchError& error) {
    return error.what();
  }
  return "no error";
}

std::string error_of(const std::string& body) {
  return parse_sweep_text_error("sweep:\n  name: t\n  launch: vgroove.yaml\n" + body);
}

TEST(SweepFile, ParsesEveryKey) {
  const auto s = parse(
      "  without: [recorder, report]\n"
      "  set: [\"scenario.distance_m=1.0\"]\n"
      "  domains: [150, 159]\n"
      "  axes:\n"
      "    - {key: sim.wall_angle_deg, values: [40, 42.5]}\n"
      "    - {key: sim.payload.com_offset_m, values: [[0, 0, 0], [0.05, 0, 0]]}\n"
      "  cases:\n"
      "    - [\"sim.wall_mu=0.7\", \"sim.wall_angle_deg=50\"]\n");
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.launch_file, kLaunchDir + "/vgroove.yaml");
  EXPECT_EQ(s.without, (std::vector<std::string>{"recorder", "report"}));
  EXPECT_EQ(s.set, (std::vector<std::string>{"scenario.distance_m=1.0"}));
  EXPECT_EQ(s.domains.first, 150);
  EXPECT_EQ(s.domains.count(), 10);
  ASSERT_EQ(s.axes.size(), 2U);
  EXPECT_EQ(s.axes[0].values, (std::vector<std::string>{"40", "42.5"}));
  // A list value is passed to --set in flow style, which the parameter reader parses as a list.
  EXPECT_EQ(s.axes[1].values, (std::vector<std::string>{"[0, 0, 0]", "[0.05, 0, 0]"}));
  ASSERT_EQ(s.cases.size(), 1U);
  EXPECT_EQ(s.cases[0].size(), 2U);
}

TEST(SweepFile, DefaultsToDomains100To199) {
  const auto s = parse("  cases: [[\"a=1\"]]\n");
  EXPECT_EQ(s.domains.first, 100);
  EXPECT_EQ(s.domains.last, 199);
}

TEST(SweepFile, UnknownKeysAreErrors) {
  EXPECT_EQ(error_of("  axis: []\n"), "s.yaml:4: key 'sweep.axis': unknown key");
  EXPECT_EQ(error_of("  axes: [{key: a, values: [1], step: 2}]\n"), "s.yaml:4: key 'sweep.axes[0].step': unknown key");
  EXPECT_EQ(parse_sweep_text_error("other: 1\n"), "s.yaml:1: key 'other': unknown key");
}

TEST(SweepFile, EmptyAxisIsAnError) {
  EXPECT_EQ(error_of("  axes: [{key: sim.wall_mu, values: []}]\n"),
            "s.yaml:4: key 'sweep.axes[0](sim.wall_mu).values': value '[]' is not a non-empty list (an empty axis has no cell)");
  EXPECT_EQ(error_of("  axes: [{key: sim.wall_mu}]\n"), "s.yaml:4: key 'sweep.axes[0](sim.wall_mu).values': missing (required)");
}

TEST(SweepFile, NonScalarValueIsAnError) {
  EXPECT_EQ(error_of("  axes: [{key: a, values: [1, {b: 2}]}]\n"),
            "s.yaml:4: key 'sweep.axes[0](a).values[1]': value '{b: 2}' is not a scalar (nor a list of scalars, for a list key)");
  EXPECT_EQ(error_of("  axes: [{key: a, values: [[1, [2, 3]]]}]\n"),
            "s.yaml:4: key 'sweep.axes[0](a).values[0]': value '[1, [2, 3]]' is not a scalar (nor a list of scalars, for a list key)");
  EXPECT_EQ(error_of("  axes: [{key: a, values: [~]}]\n"),
            "s.yaml:4: key 'sweep.axes[0](a).values[0]': value '~' is not a scalar (nor a list of scalars, for a list key)");
  EXPECT_EQ(error_of("  cases: [[{a: 1}]]\n"), "s.yaml:4: key 'sweep.cases[0][0]': value '{a: 1}' is not a string");
}

TEST(SweepFile, DuplicatesAreErrors) {
  EXPECT_EQ(error_of("  axes: [{key: a, values: [1]}, {key: a, values: [2]}]\n"),
            "s.yaml:4: key 'sweep.axes[1].key': value 'a' is an axis already");
  EXPECT_EQ(error_of("  axes: [{key: a, values: [1, 2, 1]}]\n"),
            "s.yaml:4: key 'sweep.axes[0](a).values[2]': value '1' is on this axis already");
  EXPECT_EQ(error_of("  cases: [[\"a=1\", \"a=2\"]]\n"),
            "s.yaml:4: key 'sweep.cases[0][1]': value 'a=2' sets a key already set in this list");
  EXPECT_EQ(error_of("  set: [\"a=1\"]\n  axes: [{key: a, values: [1]}]\n"),
            "s.yaml:4: key 'sweep.set': value 'a=1' sets the axis key 'a'");
}

TEST(SweepFile, OtherErrorsNameKeyAndValue) {
  EXPECT_EQ(error_of(""), "s.yaml: key 'sweep': has neither axes nor cases: no cell to run");
  EXPECT_EQ(error_of("  set: [\"distance\"]\n  cases: [[\"a=1\"]]\n"),
            "s.yaml:4: key 'sweep.set[0]': value 'distance' is not a key=value assignment");
  EXPECT_EQ(error_of("  cases: [[]]\n"), "s.yaml:4: key 'sweep.cases[0]': value '[]' is not a non-empty list of key=value");
  EXPECT_EQ(error_of("  domains: [150]\n  cases: [[\"a=1\"]]\n"),
            "s.yaml:4: key 'sweep.domains': value '[150]' is not a [first, last] pair");
  EXPECT_EQ(error_of("  domains: [150, 140]\n  cases: [[\"a=1\"]]\n"),
            "s.yaml:4: key 'sweep.domains[1]': value 140 is outside [150, 232]");
  EXPECT_THAT(parse_sweep_text_error("sweep: {name: t, launch: nowhere.yaml, cases: [[\"a=1\"]]}\n"),
              HasSubstr("key 'sweep.launch': file '" + kLaunchDir + "/nowhere.yaml' does not exist"));
  EXPECT_THAT(parse_sweep_text_error("sweep: [\n"), HasSubstr("s.yaml:2:1: YAML syntax error"));
}

TEST(SweepGrid, ExpandsTheProductLastAxisFastestThenTheCases) {
  const auto s = parse(
      "  set: [\"d=1\"]\n"
      "  axes: [{key: a, values: [1, 2]}, {key: b, values: [x, y, z]}]\n"
      "  cases: [[\"c=3\"], [\"a=9\", \"d=2\"]]\n");
  const auto cells = expand(s);
  ASSERT_EQ(cells.size(), 8U);
  EXPECT_EQ(cells[0].id, "cell-000");
  EXPECT_EQ(cells[0].axis_values, (std::vector<std::string>{"1", "x"}));
  EXPECT_EQ(cells[1].axis_values, (std::vector<std::string>{"1", "y"}));
  EXPECT_EQ(cells[3].axis_values, (std::vector<std::string>{"2", "x"}));
  EXPECT_EQ(cells[5].set, (std::vector<std::string>{"d=1", "a=2", "b=z"}));
  EXPECT_FALSE(cells[5].is_case);
  EXPECT_TRUE(cells[6].is_case);
  EXPECT_TRUE(cells[6].axis_values.empty());
  EXPECT_EQ(cells[6].assignments, (std::vector<std::string>{"c=3"}));
  // A case's own value comes last, so it wins over the sweep's `set`.
  EXPECT_EQ(cells[7].set, (std::vector<std::string>{"d=1", "a=9", "d=2"}));
  EXPECT_EQ(cells[7].index, 7U);
}

TEST(SweepGrid, CasesOnlyAndWideIds) {
  std::string cases = "  cases:\n";
  for (int i = 0; i < 1001; ++i) cases += "    - [\"a=" + std::to_string(i) + "\"]\n";
  const auto cells = expand(parse(cases));
  ASSERT_EQ(cells.size(), 1001U);
  EXPECT_EQ(cells[7].id, "cell-0007");
  EXPECT_EQ(cells[1000].id, "cell-1000");
}

TEST(SweepGrid, PicksTheCellsDomainOrTheNextFreeOne) {
  const DomainRange domains{150, 153};
  EXPECT_EQ(pick_domain(domains, 0, {}), 150);
  EXPECT_EQ(pick_domain(domains, 5, {}), 151);
  EXPECT_EQ(pick_domain(domains, 5, {151, 152}), 153);
  EXPECT_EQ(pick_domain(domains, 3, {153}), 150);
  EXPECT_THROW(pick_domain(domains, 0, {150, 151, 152, 153}), LaunchError);
}

std::string verdict(const std::string& end, bool passed, const std::string& violations, const std::string& summary) {
  return "{\n\"end\": \"" + end + "\",\n\"passed\": " + (passed ? "true" : "false") + ",\n\"violations\": [" + violations +
         "],\n\"warnings\": [\"w1\"],\n\"wall_time_s\": 3.0,\n\"summary\": {\n  \"distance_m\": 1.01,\n" + summary + "}}\n";
}

const std::string kHaltLog =
    "2026-12-22T12:40:15.000Z groove-planner ERROR tick 3156: halted (a stance foot keeps sliding (estimator): "
    "friction too low) after 1 steps\n";

TEST(SweepOutcome, WalkedStoppedSlippedFell) {
  const auto walked = classify(verdict("crawl_ended", true, "", "  \"fell\": false,\n  \"max_stance_slip_m\": 0.001"), "v", "");
  EXPECT_EQ(walked.outcome, Outcome::kWalked);
  EXPECT_DOUBLE_EQ(*walked.distance_m, 1.01);
  EXPECT_DOUBLE_EQ(*walked.worst_slip_m, 0.001);
  EXPECT_EQ(walked.warnings, (std::vector<std::string>{"w1"}));

  const auto stopped = classify(
      verdict("planner_halted", false, "\"run ended by planner_halted\"",
              "  \"fell\": false,\n  \"max_stance_slip_m\": 0.001,\n  \"settle_slip_m\": 0.004"), "v", kHaltLog);
  EXPECT_EQ(stopped.outcome, Outcome::kStopped);
  EXPECT_EQ(stopped.reason, "a stance foot keeps sliding (estimator): friction too low");
  EXPECT_DOUBLE_EQ(*stopped.worst_slip_m, 0.001);  // the verdict's slip; the start-up slide is a figure beside it

  // Halted, but the stance slip is beyond the 5 mm of a safe stop.
  const auto slid = classify(
      verdict("planner_halted", false, "\"run ended by planner_halted\"",
              "  \"fell\": false,\n  \"max_stance_slip_m\": 0.006,\n  \"settle_slip_m\": 0.004"), "v", kHaltLog);
  EXPECT_EQ(slid.outcome, Outcome::kSlipped);
  EXPECT_THAT(slid.reason, HasSubstr("run ended by planner_halted"));
  EXPECT_THAT(slid.reason, HasSubstr("6.00 mm > 5 mm"));

  const auto violated = classify(
      verdict("crawl_ended", false, "\"max_stance_slip_m 0.003 > 0.002\", \"grf_inside_percent 99 < 100\"",
              "  \"fell\": false,\n  \"max_stance_slip_m\": 0.003"), "v", "");
  EXPECT_EQ(violated.outcome, Outcome::kSlipped);
  EXPECT_EQ(violated.reason, "max_stance_slip_m 0.003 > 0.002; grf_inside_percent 99 < 100");

  // A fall wins over everything, even a verdict of the end of the crawl.
  const auto fell = classify(
      verdict("fell", false, "\"fell at sim time 3.2 s > 0\"", "  \"fell\": true,\n  \"fell_at_s\": 3.2,\n  \"max_stance_slip_m\": 0.2"),
      "v", kHaltLog);
  EXPECT_EQ(fell.outcome, Outcome::kFell);
  EXPECT_EQ(fell.reason, "fell at sim time 3.200 s");
}

TEST(SweepOutcome, OptionalFiguresAndBrokenFiles) {
  const auto old = classify(verdict("crawl_ended", true, "", "  \"fell\": false,\n  \"max_stance_slip_m\": 0.001,\n"
                                                              "  \"grf_inside_percent\": 100.0"), "v", "");
  ASSERT_EQ(old.figures.size(), key_figures().size());
  const auto at = [&](const std::string& name) {
    return old.figures[static_cast<std::size_t>(std::find(key_figures().begin(), key_figures().end(), name) - key_figures().begin())];
  };
  EXPECT_DOUBLE_EQ(*at("grf_inside_percent"), 100.0);
  EXPECT_FALSE(at("settle_slip_m").has_value());

  EXPECT_EQ(classify("{\"end\": \"crawl_ended\", \"summ", "cells/x/scenario.json", "").outcome, Outcome::kError);
  EXPECT_THAT(classify("", "cells/x/scenario.json", "").reason, HasSubstr("cells/x/scenario.json: not a complete scenario verdict"));
  const auto interrupted = classify(verdict("interrupted", false, "", "  \"fell\": false"), "v", "");
  EXPECT_EQ(interrupted.outcome, Outcome::kError);
}

TEST(SweepOutcome, HaltReasonBalancesParentheses) {
  EXPECT_EQ(halt_reason(kHaltLog), "a stance foot keeps sliding (estimator): friction too low");
  EXPECT_EQ(halt_reason("tick 5: halted (the stance does not hold the trunk) after 5 steps\n"),
            "the stance does not hold the trunk");
  EXPECT_EQ(halt_reason("no halt here\n"), "");
  EXPECT_EQ(halt_reason("halted (unterminated\nnext line)"), "");
}

TEST(SweepRecord, RoundTripsThroughCellJsonAndRejectsOtherSettings) {
  const auto s = parse("  axes: [{key: a, values: [1, \"[0.05, 0, 0]\"]}]\n  cases: [[\"b=\\\"x,y\\\"\"]]\n");
  const auto cells = expand(s);
  CellRecord record;
  record.cell = cells[1];
  record.result = classify(verdict("planner_halted", false, "\"run ended\"", "  \"fell\": false,\n  \"max_stance_slip_m\": 0.001"),
                           "v", kHaltLog);
  record.domain = 151;
  record.wall_time_s = 12.5;
  const std::string json = to_json(record, s);
  const auto back = parse_cell_json(json, cells[1]);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->result.outcome, Outcome::kStopped);
  EXPECT_EQ(back->result.reason, record.result.reason);
  EXPECT_EQ(back->result.figures, record.result.figures);
  EXPECT_EQ(back->result.warnings, record.result.warnings);
  EXPECT_EQ(back->domain, 151);
  EXPECT_DOUBLE_EQ(back->wall_time_s, 12.5);
  EXPECT_FALSE(parse_cell_json(json, cells[0]).has_value());            // another cell
  EXPECT_FALSE(parse_cell_json(json.substr(0, json.size() / 2), cells[1]).has_value());  // incomplete

  CellRecord case_record = record;
  case_record.cell = cells[2];
  const std::string csv = envelope_csv(s, {record, case_record});
  EXPECT_THAT(csv, HasSubstr("cell,kind,a,settings,outcome,reason,distance_m,worst_slip_m,sim_time_s,"));
  EXPECT_THAT(csv, HasSubstr("\ncell-001,grid,\"[0.05, 0, 0]\",\"a=[0.05, 0, 0]\",stopped,a stance foot keeps sliding"));
  EXPECT_THAT(csv, HasSubstr("\ncell-002,case,,\"b=\"\"x,y\"\"\",stopped,"));
  const std::string envelope = envelope_json(s, {record}, {"cell-000", "cell-002"});
  EXPECT_THAT(envelope, HasSubstr("\"not_run\": [\"cell-000\", \"cell-002\"]"));
  EXPECT_THAT(envelope, HasSubstr("{\"key\": \"a\", \"values\": [\"1\", \"[0.05, 0, 0]\"]}"));
}

}  // namespace
}  // namespace groove::launch
