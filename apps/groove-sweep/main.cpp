// groove-sweep: runs one launch file over a grid of --set values (a sweep file, deploy/sweeps/),
// each cell a groove-launch of its own, in its own folder and DDS domain, --jobs at a time; then
// writes envelope.json, envelope.csv, a heat map per pair of axes and envelope.html.
// apps/groove-sweep/README.md documents the file format, the outputs and the --jobs choice.
// The parsing, the grid and the outcomes are components/launch (sweep.hpp, sweep_result.hpp).

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "groove/launch/supervisor.hpp"
#include "groove/launch/sweep.hpp"
#include "groove/launch/sweep_result.hpp"
#include "groove/runtime/command_line.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/shutdown.hpp"

namespace {

using namespace groove;
using namespace std::chrono_literals;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kPlotsScript = "groove-sweep-plots.py";
constexpr const char* kCellResult = "cell.json";
// Measured on the 2-core machine (README.md): 2 lockstep launches at a time lose no speed per
// run; a third makes every run slower than running them in turn.
constexpr unsigned kCoresPerJob = 1;
// groove-launch stops its processes in turn, each within the launch's stop_grace_s: this covers
// a launch of several processes; after it, the remaining ones get SIGTERM, then SIGKILL.
constexpr auto kStopWait = 60s;

std::string read_file(const fs::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

void write_file(const fs::path& path, const std::string& text) {
  const fs::path partial = path.string() + ".partial";
  {
    std::ofstream file(partial);
    file << text;
    if (!file.flush()) throw std::runtime_error("cannot write " + partial.string());
  }
  fs::rename(partial, path);  // complete or absent: what --resume relies on
}

std::string join(const std::vector<std::string>& parts, const char* separator) {
  std::string text;
  for (const auto& part : parts) text += (text.empty() ? "" : separator) + part;
  return text;
}

// The last line of a log that says what went wrong (an ERROR line, else the last line), without
// its time stamp.
std::string failure_line(const std::string& log) {
  std::istringstream lines(log);
  std::string line, last, error;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    last = line;
    if (line.find(" ERROR ") != std::string::npos) error = line;
  }
  std::string found = error.empty() ? last : error;
  if (const auto at = found.find(" ERROR "); at != std::string::npos) found = found.substr(at + 7);
  while (!found.empty() && found.front() == ' ') found.erase(0, 1);
  return found.empty() ? "(no output)" : found;
}

struct Options {
  launch::SweepDescription sweep;
  std::vector<launch::SweepCell> cells;
  fs::path out;
  unsigned jobs = 1;
  bool resume = false;
  std::string groove_launch;
  fs::path plots_script;
};

launch::DomainRange parse_domains(const std::string& text) {
  const auto dash = text.find('-');
  launch::DomainRange range;
  try {
    std::size_t used = 0;
    range.first = std::stoi(text.substr(0, dash), &used);
    if (dash == std::string::npos || used != dash) throw std::invalid_argument(text);
    range.last = std::stoi(text.substr(dash + 1), &used);
    if (used != text.size() - dash - 1) throw std::invalid_argument(text);
  } catch (const std::logic_error&) {
    throw runtime::UsageError("--domains " + text + ": expected FIRST-LAST, e.g. 150-159");
  }
  if (range.first < 0 || range.last > 232 || range.first > range.last) {
    throw runtime::UsageError("--domains " + text + ": expected 0 <= FIRST <= LAST <= 232");
  }
  return range;
}

Options parse(const runtime::CommandLine& command_line) {
  if (command_line.positionals().size() != 1) throw runtime::UsageError("expected exactly one SWEEP file (see --help)");
  // The common options of every groove program that a sweep does not take: each cell's launch
  // file names its DDS profile and parameter files, the sweep its domains.
  for (const char* option : {"config", "domain", "dds-profile", "dds-profiles-file", "dds-interface", "dds-security-dir",
                             "dds-identity"}) {
    if (command_line.has(option)) {
      throw runtime::UsageError(std::string("--") + option +
                                " is per cell: the launch file sets it (--domains for the cells' domains)");
    }
  }
  Options o;
  o.sweep = launch::load_sweep_file(command_line.positionals()[0]);
  for (const auto& assignment : command_line.values("set")) o.sweep.set.push_back(assignment);
  if (const auto domains = command_line.value("domains")) o.sweep.domains = parse_domains(*domains);
  o.cells = launch::expand(o.sweep);
  const unsigned cores = std::max(1U, std::thread::hardware_concurrency());
  o.jobs = std::max(1U, cores / kCoresPerJob);
  if (const auto jobs = command_line.value("jobs")) {
    char* end = nullptr;
    const long n = std::strtol(jobs->c_str(), &end, 10);
    if (jobs->empty() || *end != '\0' || n < 1 || n > 64) throw runtime::UsageError("--jobs " + *jobs + ": expected 1..64");
    o.jobs = static_cast<unsigned>(n);
  }
  if (static_cast<int>(o.jobs) > o.sweep.domains.count()) {
    throw runtime::UsageError("--jobs " + std::to_string(o.jobs) + " needs as many DDS domains; the sweep has " +
                              std::to_string(o.sweep.domains.count()));
  }
  o.out = fs::absolute(command_line.value("out").value_or(std::string(GROOVE_SOURCE_DIR) + "/build/sweeps/" + o.sweep.name));
  o.resume = command_line.has("resume");
  // Found now: /proc/self/exe no longer resolves once this program's file is replaced (a rebuild).
  const fs::path self = fs::canonical("/proc/self/exe");
  o.groove_launch = launch::find_executable("groove-launch", self.string());
  o.plots_script = self.parent_path() / kPlotsScript;
  if (access(o.plots_script.c_str(), X_OK) != 0) throw std::runtime_error(o.plots_script.string() + ": plots script not found");
  return o;
}

std::vector<std::string> launch_arguments(const Options& o, const launch::SweepCell& cell) {
  std::vector<std::string> arguments = {o.sweep.launch_file};
  for (const auto& name : o.sweep.without) arguments.insert(arguments.end(), {"--without", name});
  for (const auto& assignment : cell.set) arguments.insert(arguments.end(), {"--set", assignment});
  return arguments;
}

fs::path cell_dir(const Options& o, const launch::SweepCell& cell) { return o.out / "cells" / cell.id; }

std::string describe(const launch::SweepCell& cell) { return cell.id + " (" + join(cell.assignments, ", ") + ")"; }

// Every cell through `groove-launch --check` (launch file, --without names, --set keys and
// values against the parameter files) before any cell starts: a typo fails the sweep at once.
// Their output goes to a temporary folder, removed afterwards.
void check_cells(const Options& o) {
  const fs::path logs = fs::temp_directory_path() / ("groove-sweep-check." + std::to_string(getpid()));
  struct Remove {
    fs::path path;
    ~Remove() {
      std::error_code ignored;
      fs::remove_all(path, ignored);
    }
  } remove{logs};
  for (const auto& cell : o.cells) {
    if (runtime::shutdown_requested()) throw std::runtime_error("interrupted");
    launch::Supervisor supervisor(logs.string(), false);
    auto arguments = launch_arguments(o, cell);
    arguments.push_back("--check");
    supervisor.start(cell.id, o.groove_launch, arguments, {});
    std::optional<launch::ProcessExit> exit;
    while (!exit) {
      for (const auto& e : supervisor.poll(20ms)) exit = e;
    }
    if (exit->signaled || exit->exit_code != 0) {
      throw std::runtime_error(o.sweep.source + ": " + describe(cell) + ": " +
                               failure_line(read_file(logs / (cell.id + ".log"))));
    }
  }
}

struct Running {
  const launch::SweepCell* cell;
  int domain;
  Clock::time_point started;
  std::unique_ptr<launch::Supervisor> supervisor;
};

launch::CellRecord finish(const Options& o, const Running& run, const launch::ProcessExit& exit) {
  const fs::path dir = cell_dir(o, *run.cell);
  launch::CellRecord record;
  record.cell = *run.cell;
  record.domain = run.domain;
  record.wall_time_s = std::chrono::duration<double>(Clock::now() - run.started).count();
  const fs::path verdict = dir / "scenario.json";
  if (fs::exists(verdict)) {
    record.result = launch::classify(read_file(verdict), verdict.string(), read_file(dir / "planner.log"));
  } else {
    record.result.reason = "no scenario.json";
  }
  if (record.result.outcome == launch::Outcome::kError) {
    record.result.reason += "; groove-launch " + exit.describe() + ": " + failure_line(read_file(dir / "launch.log"));
  }
  write_file(dir / kCellResult, launch::to_json(record, o.sweep));
  return record;
}

std::string figure(const std::optional<double>& value, double scale, const char* unit) {
  if (!value) return std::string("n/a ") + unit;
  char text[48];
  std::snprintf(text, sizeof text, "%.*f %s", scale > 1.0 ? 2 : 3, *value * scale, unit);
  return text;
}

void print_progress(std::size_t done, std::size_t total, const launch::CellRecord& r) {
  GROOVE_LOG_INFO("[%zu/%zu] %s: %s (%s), distance %s, worst slip %s, wall %.1f s", done, total, describe(r.cell).c_str(),
                  to_string(r.result.outcome), r.result.reason.c_str(), figure(r.result.distance_m, 1.0, "m").c_str(),
                  figure(r.result.worst_slip_m, 1e3, "mm").c_str(), r.wall_time_s);
}

// Runs the plots script beside this program (its #! line names Debian's python3) on DIR.
void run_plots(const fs::path& script, const fs::path& out) {
  launch::Supervisor supervisor("", true);
  supervisor.start("plots", script.string(), {out.string()}, {});
  std::optional<launch::ProcessExit> exit;
  while (!exit) {
    for (const auto& e : supervisor.poll(50ms)) exit = e;
  }
  if (exit->signaled || exit->exit_code != 0) {
    throw std::runtime_error(std::string(kPlotsScript) + " " + exit->describe() + "; envelope.json and envelope.csv are in " +
                             out.string());
  }
}

int sweep_main(const runtime::CommandLine& command_line) {
  const Options o = parse(command_line);
  GROOVE_LOG_INFO("sweep '%s': %zu cells of %s, %u at a time, DDS domains %d-%d, output in %s", o.sweep.name.c_str(),
                  o.cells.size(), o.sweep.launch_file.c_str(), o.jobs, o.sweep.domains.first, o.sweep.domains.last,
                  o.out.c_str());
  check_cells(o);  // before anything in DIR is touched
  GROOVE_LOG_INFO("every cell checked by groove-launch --check");
  if (command_line.has("check")) return 0;

  std::map<std::size_t, launch::CellRecord> records;
  std::vector<const launch::SweepCell*> pending;
  for (const auto& cell : o.cells) {
    const fs::path dir = cell_dir(o, cell);
    if (o.resume && fs::exists(dir / kCellResult)) {
      auto record = launch::parse_cell_json(read_file(dir / kCellResult), cell);
      if (record && record->result.outcome != launch::Outcome::kError) {
        records.emplace(cell.index, std::move(*record));
        continue;
      }
    }
    fs::remove_all(dir);  // a cell runs from an empty folder: no file of an earlier run is read
    pending.push_back(&cell);
  }
  if (o.resume) GROOVE_LOG_INFO("--resume: %zu cells finished already, %zu to run", records.size(), pending.size());

  std::vector<Running> running;
  std::size_t next = 0;
  while (!runtime::shutdown_requested() && (next < pending.size() || !running.empty())) {
    while (running.size() < o.jobs && next < pending.size()) {
      const launch::SweepCell& cell = *pending[next++];
      std::vector<int> in_use;
      for (const auto& r : running) in_use.push_back(r.domain);
      Running run{&cell, launch::pick_domain(o.sweep.domains, cell.index, in_use), Clock::now(),
                  std::make_unique<launch::Supervisor>(cell_dir(o, cell).string(), false)};
      auto arguments = launch_arguments(o, cell);
      arguments.insert(arguments.end(), {"--domain", std::to_string(run.domain), "--out", cell_dir(o, cell).string()});
      run.supervisor->start("launch", o.groove_launch, arguments, {});
      running.push_back(std::move(run));
    }
    for (auto it = running.begin(); it != running.end();) {
      const auto exits = it->supervisor->poll(0ms);
      if (exits.empty()) {
        ++it;
        continue;
      }
      auto record = finish(o, *it, exits.front());
      records.emplace(record.cell.index, record);
      print_progress(records.size(), o.cells.size(), record);
      it = running.erase(it);
    }
    runtime::sleep_unless_shutdown(100ms);
  }

  const bool interrupted = !running.empty() || next < pending.size();
  if (!running.empty()) {
    GROOVE_LOG_INFO("stop requested: stopping the %zu running launches (their cells stay unfinished)", running.size());
    for (const auto& run : running) kill(run.supervisor->pid("launch"), SIGINT);  // groove-launch's clean stop
    const auto deadline = Clock::now() + kStopWait;
    while (Clock::now() < deadline &&
           std::any_of(running.begin(), running.end(), [](const Running& r) { return r.supervisor->running("launch"); })) {
      for (auto& run : running) run.supervisor->poll(0ms);
      std::this_thread::sleep_for(50ms);
    }
    for (auto& run : running) run.supervisor->stop_all(2s);
  }

  std::vector<launch::CellRecord> finished;
  std::vector<std::string> not_run;
  std::map<std::string, int> counts;
  for (const auto& cell : o.cells) {
    const auto it = records.find(cell.index);
    if (it == records.end()) {
      not_run.push_back(cell.id);
      continue;
    }
    finished.push_back(it->second);
    ++counts[to_string(it->second.result.outcome)];
  }
  fs::create_directories(o.out);
  write_file(o.out / "envelope.json", launch::envelope_json(o.sweep, finished, not_run));
  write_file(o.out / "envelope.csv", launch::envelope_csv(o.sweep, finished));
  run_plots(o.plots_script, o.out);
  std::string tally;
  for (const auto& [outcome, count] : counts) tally += (tally.empty() ? "" : ", ") + std::to_string(count) + " " + outcome;
  GROOVE_LOG_INFO("sweep '%s': %zu of %zu cells finished (%s); %s/envelope.html", o.sweep.name.c_str(), finished.size(),
                  o.cells.size(), tally.empty() ? "none" : tally.c_str(), o.out.c_str());
  if (interrupted) {
    GROOVE_LOG_ERROR("interrupted: %zu cells not run; `--resume` runs them", not_run.size());
    return 1;
  }
  if (counts.count("error") > 0) {
    GROOVE_LOG_ERROR("%d cells could not be judged (outcome error: see their launch.log); `--resume` runs them again",
                     counts["error"]);
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return groove::runtime::run_main(
      "groove-sweep", argc, argv,
      "groove-sweep SWEEP.yaml [--jobs N] [--out DIR] [--resume] [--domains FIRST-LAST] [--set key=value ...] [--check]\n"
      "  runs the sweep's launch file once per cell (apps/groove-sweep/README.md); --set adds a setting to every cell",
      {{"jobs", groove::runtime::OptionKind::kValue, "launches at a time (default: one per core)"},
       {"out", groove::runtime::OptionKind::kValue, "output folder (default build/sweeps/<sweep name>)"},
       {"resume", groove::runtime::OptionKind::kFlag, "keep the cells already finished in the output folder"},
       {"domains", groove::runtime::OptionKind::kValue,
        "DDS domains of the cells, FIRST-LAST (default: the sweep's `domains`, else 100-199)"},
       {"check", groove::runtime::OptionKind::kFlag,
        "check the sweep file and every cell (groove-launch --check), then exit without running any"}},
      sweep_main);
}
