#pragma once
// What one sweep cell came to, from its scenario.json (groove-scenario --summary: `end`,
// `passed`, `violations`, `warnings`, `summary`{...}) and its planner.log, and the files a sweep
// writes: each cell's cell.json (its result file; complete once it exists, written by rename),
// and envelope.json / envelope.csv over every cell.
//
// Outcome, in this order of precedence:
//   fell     summary.fell
//   walked   passed and end == "crawl_ended"
//   stopped  end == "planner_halted" and worst slip <= 5 mm; the reason from the planner's log
//            line "halted (<reason>)"
//   slipped  anything else (limits violated): the reason is the violations
//   error    no usable scenario.json, or end == "interrupted" (the launch failed): the reason
//            says why
// The worst slip is summary.max_stance_slip_m: the verdict's own slip, judged after settle_s, as
// the verdict's limits are (Step 12 keeps them). The honest figures — slip from the first
// touch-down, the start-up slide, the cone shares — are columns beside it, and the scenario's
// warnings (its honest limits) are kept with each cell.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "groove/launch/sweep.hpp"

namespace groove::launch {

enum class Outcome { kWalked, kStopped, kSlipped, kFell, kError };
const char* to_string(Outcome outcome);
// The largest worst slip of a robot that "stopped safely".
inline constexpr double kStoppedMaxSlip_m = 0.005;

// The scenario summary's key figures copied into the envelope, in its column order; the newer
// ones (settle_slip_m onwards) are absent from older scenario.json files.
const std::vector<std::string>& key_figures();

struct CellResult {
  Outcome outcome = Outcome::kError;
  std::string reason;
  std::string end;                                 // scenario.json's `end`, empty for an error
  std::optional<double> distance_m;
  std::optional<double> worst_slip_m;
  std::vector<std::optional<double>> figures;      // per key_figures(), absent when not in the file
  std::vector<std::string> warnings;
};

// Classifies a finished run. `scenario_json`: the text of scenario.json (`source` names it in
// errors); `planner_log`: the text of planner.log (may be empty). A scenario.json that is not
// valid JSON or lacks `end`/`summary` gives Outcome::kError.
CellResult classify(const std::string& scenario_json, const std::string& source, const std::string& planner_log);

// The reason of the planner's log line "... halted (<reason>) ...", parentheses balanced; empty
// when there is none.
std::string halt_reason(const std::string& planner_log);

// A cell's record: what cell.json holds and envelope.json lists.
struct CellRecord {
  SweepCell cell;
  CellResult result;
  int domain = 0;
  double wall_time_s = 0.0;
};

std::string to_json(const CellRecord& record, const SweepDescription& sweep);
// Reads a cell.json back; nullopt when it is not a complete record of `cell` (other settings: the
// sweep file changed since).
std::optional<CellRecord> parse_cell_json(const std::string& text, const SweepCell& cell);

// envelope.json: the sweep (name, file, launch, axes, cells in index order), one record per
// finished cell, and the ids of the cells not run (interrupted).
std::string envelope_json(const SweepDescription& sweep, const std::vector<CellRecord>& records,
                          const std::vector<std::string>& not_run);
// envelope.csv: one row per finished cell: cell, kind, one column per axis key (a case's value for
// that key, if it sets it), the cell's own settings, outcome, reason, distance_m, worst_slip_m,
// the key figures, warnings, domain, wall_time_s.
std::string envelope_csv(const SweepDescription& sweep, const std::vector<CellRecord>& records);

}  // namespace groove::launch
