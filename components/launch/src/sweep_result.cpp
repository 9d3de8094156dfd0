#include "groove/launch/sweep_result.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <yaml-cpp/yaml.h>

#include "groove/runtime/json.hpp"

namespace groove::launch {
namespace {

using runtime::json_string;

// JSON is YAML's flow style: yaml-cpp reads scenario.json and cell.json (the project has no JSON
// parser, and needs none for these few fields).
std::optional<YAML::Node> parse_json(const std::string& text) {
  try {
    YAML::Node root = YAML::Load(text);
    if (root.IsMap()) return root;
  } catch (const YAML::Exception&) {
  }
  return std::nullopt;
}

std::optional<double> number(const YAML::Node& node) {
  if (!node || !node.IsScalar()) return std::nullopt;
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value) || !std::isfinite(value)) return std::nullopt;
  return value;
}

bool boolean(const YAML::Node& node) {
  bool value = false;
  return node && node.IsScalar() && YAML::convert<bool>::decode(node, value) && value;
}

std::string scalar(const YAML::Node& node) { return node && node.IsScalar() ? node.Scalar() : std::string(); }

std::vector<std::string> scalars(const YAML::Node& node) {
  std::vector<std::string> values;
  if (!node || !node.IsSequence()) return values;
  for (const auto& item : node) values.push_back(scalar(item));
  return values;
}

std::string join(const std::vector<std::string>& parts, const char* separator) {
  std::string text;
  for (const auto& part : parts) text += (text.empty() ? "" : separator) + part;
  return text;
}

std::string json_number(const std::optional<double>& value) {
  if (!value || !std::isfinite(*value)) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", *value);
  return text;
}

std::string json_strings(const std::vector<std::string>& values) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i) text += (i > 0 ? ", " : "") + json_string(values[i]);
  return text + "]";
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

void append_csv_row(std::string& text, const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) text += ',';
    text += csv_field(fields[i]);
  }
  text += '\n';
}

std::string csv_number(const std::optional<double>& value) { return value ? json_number(value) : ""; }

}  // namespace

const char* to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::kWalked: return "walked";
    case Outcome::kStopped: return "stopped";
    case Outcome::kSlipped: return "slipped";
    case Outcome::kFell: return "fell";
    case Outcome::kError: return "error";
  }
  return "unknown";
}

const std::vector<std::string>& key_figures() {
  static const std::vector<std::string> names = {
      "sim_time_s", "crawl_time_s", "steps", "max_stance_slip_m", "grf_inside_percent", "min_friction_margin_N",
      "qp_failures", "max_com_error_m", "max_orientation_error_deg", "velocity_rmse_m_s", "horizontal_drift_percent",
      "feedback_ratio", "settle_slip_m", "max_stance_slip_from_touchdown_m", "max_stance_drift_path_m", "actual_grf_in_controller_cone_percent",
      "actual_grf_in_true_cone_percent", "max_actual_friction_ratio"};
  return names;
}

std::string halt_reason(const std::string& planner_log) {
  const std::string marker = "halted (";
  const std::size_t start = planner_log.find(marker);
  if (start == std::string::npos) return "";
  const std::size_t from = start + marker.size();
  int depth = 1;
  for (std::size_t i = from; i < planner_log.size() && planner_log[i] != '\n'; ++i) {
    if (planner_log[i] == '(') ++depth;
    if (planner_log[i] == ')' && --depth == 0) return planner_log.substr(from, i - from);
  }
  return "";
}

CellResult classify(const std::string& scenario_json, const std::string& source, const std::string& planner_log) {
  CellResult result;
  const auto root = parse_json(scenario_json);
  if (!root || !(*root)["end"] || !(*root)["summary"] || !(*root)["summary"].IsMap()) {
    result.reason = source + ": not a complete scenario verdict (no valid JSON with 'end' and 'summary')";
    return result;
  }
  const YAML::Node summary = (*root)["summary"];
  result.end = scalar((*root)["end"]);
  result.distance_m = number(summary["distance_m"]);
  result.worst_slip_m = number(summary["max_stance_slip_m"]);
  for (const auto& name : key_figures()) result.figures.push_back(number(summary[name]));
  result.warnings = scalars((*root)["warnings"]);
  for (const auto& warning : scalars(summary["warnings"])) result.warnings.push_back(warning);

  const bool passed = boolean((*root)["passed"]);
  const std::vector<std::string> violations = scalars((*root)["violations"]);
  char slip_mm[64];
  std::snprintf(slip_mm, sizeof slip_mm, "%.2f mm", result.worst_slip_m.value_or(0.0) * 1e3);
  if (boolean(summary["fell"])) {
    result.outcome = Outcome::kFell;
    const auto at = number(summary["fell_at_s"]);
    char text[64];
    std::snprintf(text, sizeof text, "fell at sim time %.3f s", at.value_or(0.0));
    result.reason = text;
  } else if (result.end == "interrupted") {
    result.reason = "the run was interrupted before its end";
  } else if (passed && result.end == "crawl_ended") {
    result.outcome = Outcome::kWalked;
    result.reason = "every limit holds";
  } else if (result.end == "planner_halted" && result.worst_slip_m.value_or(0.0) <= kStoppedMaxSlip_m) {
    result.outcome = Outcome::kStopped;
    const std::string reason = halt_reason(planner_log);
    result.reason = reason.empty() ? "planner halted (no \"halted (...)\" line in planner.log)" : reason;
  } else {
    result.outcome = Outcome::kSlipped;
    result.reason = !violations.empty() ? join(violations, "; ") : "run ended by " + result.end;
    if (result.end == "planner_halted") {
      result.reason += "; halted (" + halt_reason(planner_log) + ") with a worst slip of " + slip_mm + " > 5 mm";
    }
  }
  return result;
}

std::string to_json(const CellRecord& r, const SweepDescription& sweep) {
  std::string axes = "{";
  for (std::size_t a = 0; a < r.cell.axis_values.size() && a < sweep.axes.size(); ++a) {
    axes += (a > 0 ? ", " : "") + json_string(sweep.axes[a].key) + ": " + json_string(r.cell.axis_values[a]);
  }
  axes += "}";
  std::string figures = "{";
  for (std::size_t i = 0; i < key_figures().size(); ++i) {
    figures += (i > 0 ? ", " : "") + json_string(key_figures()[i]) + ": " +
               json_number(i < r.result.figures.size() ? r.result.figures[i] : std::nullopt);
  }
  figures += "}";
  return "{\"cell\": " + json_string(r.cell.id) + ", \"index\": " + std::to_string(r.cell.index) +
         ", \"kind\": " + (r.cell.is_case ? "\"case\"" : "\"grid\"") + ",\n \"axes\": " + axes +
         ",\n \"assignments\": " + json_strings(r.cell.assignments) + ",\n \"set\": " + json_strings(r.cell.set) +
         ",\n \"outcome\": " + json_string(to_string(r.result.outcome)) + ", \"reason\": " + json_string(r.result.reason) +
         ", \"end\": " + json_string(r.result.end) + ",\n \"distance_m\": " + json_number(r.result.distance_m) +
         ", \"worst_slip_m\": " + json_number(r.result.worst_slip_m) + ",\n \"figures\": " + figures +
         ",\n \"warnings\": " + json_strings(r.result.warnings) + ",\n \"domain\": " + std::to_string(r.domain) +
         ", \"wall_time_s\": " + json_number(r.wall_time_s) + "}";
}

std::optional<CellRecord> parse_cell_json(const std::string& text, const SweepCell& cell) {
  const auto root = parse_json(text);
  if (!root || scalar((*root)["cell"]) != cell.id || scalars((*root)["set"]) != cell.set) return std::nullopt;
  CellRecord record;
  record.cell = cell;
  const std::string outcome = scalar((*root)["outcome"]);
  bool known = false;
  for (const Outcome o : {Outcome::kWalked, Outcome::kStopped, Outcome::kSlipped, Outcome::kFell, Outcome::kError}) {
    if (outcome == to_string(o)) {
      record.result.outcome = o;
      known = true;
    }
  }
  const auto wall = number((*root)["wall_time_s"]);
  if (!known || !wall) return std::nullopt;
  record.result.reason = scalar((*root)["reason"]);
  record.result.end = scalar((*root)["end"]);
  record.result.distance_m = number((*root)["distance_m"]);
  record.result.worst_slip_m = number((*root)["worst_slip_m"]);
  for (const auto& name : key_figures()) record.result.figures.push_back(number((*root)["figures"][name]));
  record.result.warnings = scalars((*root)["warnings"]);
  record.domain = static_cast<int>(number((*root)["domain"]).value_or(0.0));
  record.wall_time_s = *wall;
  return record;
}

std::string envelope_json(const SweepDescription& sweep, const std::vector<CellRecord>& records,
                          const std::vector<std::string>& not_run) {
  std::string axes = "[";
  for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
    axes += std::string(a > 0 ? ",\n  " : "\n  ") + "{\"key\": " + json_string(sweep.axes[a].key) +
            ", \"values\": " + json_strings(sweep.axes[a].values) + "}";
  }
  axes += sweep.axes.empty() ? "]" : "\n]";
  std::string cells = "[";
  for (std::size_t i = 0; i < records.size(); ++i) cells += (i > 0 ? ",\n" : "\n") + to_json(records[i], sweep);
  cells += records.empty() ? "]" : "\n]";
  return "{\"sweep\": " + json_string(sweep.name) + ",\n\"file\": " + json_string(sweep.source) +
         ",\n\"launch\": " + json_string(sweep.launch_file) + ",\n\"without\": " + json_strings(sweep.without) +
         ",\n\"set\": " + json_strings(sweep.set) + ",\n\"stopped_max_slip_m\": " + json_number(kStoppedMaxSlip_m) +
         ",\n\"axes\": " + axes + ",\n\"cases\": " + std::to_string(sweep.cases.size()) + ",\n\"cells\": " + cells +
         ",\n\"not_run\": " + json_strings(not_run) + "}\n";
}

std::string envelope_csv(const SweepDescription& sweep, const std::vector<CellRecord>& records) {
  std::vector<std::string> header = {"cell", "kind"};
  for (const auto& axis : sweep.axes) header.push_back(axis.key);
  for (const char* name : {"settings", "outcome", "reason", "distance_m", "worst_slip_m"}) header.emplace_back(name);
  for (const auto& name : key_figures()) header.push_back(name);
  for (const char* name : {"warnings", "domain", "wall_time_s"}) header.emplace_back(name);
  std::string text;
  append_csv_row(text, header);
  for (const auto& r : records) {
    std::vector<std::string> row = {r.cell.id, r.cell.is_case ? "case" : "grid"};
    for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
      std::string value = a < r.cell.axis_values.size() ? r.cell.axis_values[a] : "";
      for (const auto& assignment : r.cell.assignments) {  // a case that sets this axis's key
        if (r.cell.is_case && assignment.rfind(sweep.axes[a].key + "=", 0) == 0) {
          value = assignment.substr(sweep.axes[a].key.size() + 1);
        }
      }
      row.push_back(value);
    }
    row.push_back(join(r.cell.assignments, " "));
    row.emplace_back(to_string(r.result.outcome));
    row.push_back(r.result.reason);
    row.push_back(csv_number(r.result.distance_m));
    row.push_back(csv_number(r.result.worst_slip_m));
    for (std::size_t i = 0; i < key_figures().size(); ++i) {
      row.push_back(csv_number(i < r.result.figures.size() ? r.result.figures[i] : std::nullopt));
    }
    row.push_back(join(r.result.warnings, "; "));
    row.push_back(std::to_string(r.domain));
    row.push_back(csv_number(r.wall_time_s));
    append_csv_row(text, row);
  }
  return text;
}

}  // namespace groove::launch
