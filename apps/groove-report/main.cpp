// groove-report: the report of a recorded simulated run. Reads an MCAP file of `groove-topic
// record`, judges the run with evaluation::RunEvaluator (the figures the tests assert on) and
// writes into DIR: summary.json, the time series as CSV (time_series.hpp), the plots (PNG) and
// report.html, which shows them with the summary and needs nothing else. The plots and the page
// are drawn by groove-report-plots.py (plots.py in the sources, installed beside this program),
// with Debian's python3-matplotlib.

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "groove/runtime/json.hpp"
#include "groove/evaluation/run_evaluator.hpp"
#include "groove/mcap/reader.hpp"
#include "groove/runtime/command_line.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/shutdown.hpp"
#include "recording.hpp"
#include "time_series.hpp"

namespace {

using namespace groove;
using runtime::json_string;
namespace fs = std::filesystem;

constexpr const char* kPlotsScript = "groove-report-plots.py";
constexpr std::uint64_t kInvalidLogLimit = 5;  // per topic; the rest are counted

struct Options {
  fs::path input;
  fs::path out;
  evaluation::EvaluationConfig evaluation;
  bool rate_given = false;  // else the rate is read off the recording
  std::uint64_t stride = 1;
};

double number_option(const runtime::CommandLine& cl, const char* name, double fallback, double min, double max) {
  const auto text = cl.value(name);
  if (!text) return fallback;
  char* end = nullptr;
  const double value = std::strtod(text->c_str(), &end);
  if (text->empty() || *end != '\0' || !std::isfinite(value) || value < min || value > max) {
    throw runtime::UsageError("--" + std::string(name) + " " + *text + ": expected a number in [" +
                              std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return value;
}

Options parse(const runtime::CommandLine& cl) {
  if (cl.positionals().size() != 1) throw runtime::UsageError("expected one recording FILE.mcap (see --help)");
  Options o;
  o.input = cl.positionals()[0];
  if (!fs::is_regular_file(o.input)) throw std::runtime_error(o.input.string() + ": no such file");
  o.out = cl.value("out") ? fs::path(*cl.value("out")) : fs::absolute(o.input).parent_path();
  o.rate_given = cl.has("rate");
  o.evaluation.rate_hz = number_option(cl, "rate", o.evaluation.rate_hz, 1.0, 1e5);
  o.evaluation.settle_s = number_option(cl, "settle-s", o.evaluation.settle_s, 0.0, 1e6);
  const double stride = number_option(cl, "stride", 1.0, 1.0, 1e6);
  if (stride != std::floor(stride)) throw runtime::UsageError("--stride: expected a whole number of ticks");
  o.stride = static_cast<std::uint64_t>(stride);
  return o;
}

// The HAL rate of a recorded run from its hal/state stamps, which are on the bridge's clock (tick ·
// period in lockstep, the wall clock in real time): the mean period from the first to the last
// sample, to the microsecond. Nothing with fewer than two ticks.
class RateSink final : public report::SampleSink {
 public:
  void on_hal(const HalState& hal, std::int64_t) override {
    if (!first_) first_ = hal;
    last_ = hal;
  }
  void on_truth(const GroundTruth&) override {}
  void on_reference(const PlannerReference&) override {}
  void on_grf(const GrfReport&) override {}
  void on_estimate(const BaseState&) override {}
  void on_command(const JointCommand&, std::int64_t) override {}
  void on_invalid(std::string_view, std::string_view) override {}

  std::optional<double> rate_hz() const {
    if (!first_ || last_.tick <= first_->tick || last_.stamp_ns <= first_->stamp_ns) return std::nullopt;
    const double period_ns = static_cast<double>(last_.stamp_ns - first_->stamp_ns) / static_cast<double>(last_.tick - first_->tick);
    return 1e9 / (std::round(period_ns / 1e3) * 1e3);
  }

 private:
  std::optional<HalState> first_;
  HalState last_;
};

// Feeds the evaluator and the time series; counts and reports invalid samples.
class ReportSink final : public report::SampleSink {
 public:
  ReportSink(evaluation::RunEvaluator& evaluator, report::TimeSeries& series) : evaluator_(evaluator), series_(series) {}

  void on_truth(const GroundTruth& truth) override {
    evaluator_.add_truth(truth);
    series_.add_truth(truth);
  }
  void on_reference(const PlannerReference& reference) override {
    evaluator_.add_reference(reference);
    series_.add_reference(reference);
  }
  void on_grf(const GrfReport& grf) override {
    evaluator_.add_grf(grf);
    series_.add_grf(grf);
  }
  void on_estimate(const BaseState& estimate) override {
    evaluator_.add_estimate(estimate);
    series_.add_estimate(estimate);
  }
  void on_hal(const HalState& hal, std::int64_t receive_ns) override { evaluator_.add_hal(hal, receive_ns); }
  void on_command(const JointCommand& command, std::int64_t receive_ns) override {
    evaluator_.add_command(command, receive_ns);
  }
  void on_invalid(std::string_view topic, std::string_view field) override {
    evaluator_.add_invalid();
    if (++invalid_[std::string(topic)] <= kInvalidLogLimit) {
      GROOVE_LOG_WARN("%.*s: invalid sample (%.*s)", static_cast<int>(topic.size()), topic.data(),
                      static_cast<int>(field.size()), field.data());
    }
  }

 private:
  evaluation::RunEvaluator& evaluator_;
  report::TimeSeries& series_;
  std::map<std::string, std::uint64_t> invalid_;
};

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

// The evaluator's object with one more key, "report": what was read and how it was judged. Every
// value comes from the file and the options, so the same file gives the same text.
std::string summary_json(const evaluation::Summary& summary, const Options& o, const report::RecordingContents& contents) {
  const double wall_s = static_cast<double>(contents.last_log_time_ns - contents.first_log_time_ns) * 1e-9;
  std::string messages, invalid;
  for (const auto& [topic, counts] : contents.topics) {
    messages += (messages.empty() ? "" : ", ") + json_string(topic) + ": " + std::to_string(counts.messages);
    invalid += (invalid.empty() ? "" : ", ") + json_string(topic) + ": " + std::to_string(counts.invalid);
  }
  std::string report = "{\n";
  report += "    \"input\": " + json_string(o.input.filename().string()) + ",\n";
  report += "    \"rate_hz\": " + fixed(o.evaluation.rate_hz, 3) + ",\n";
  report += "    \"settle_s\": " + fixed(o.evaluation.settle_s, 3) + ",\n";
  report += "    \"recording_wall_time_s\": " + fixed(wall_s, 3) + ",\n";
  report += "    \"real_time_factor\": " + fixed(wall_s > 0.0 ? summary.sim_time_s / wall_s : 0.0, 4) + ",\n";
  report += "    \"messages\": {" + messages + "},\n";
  report += "    \"invalid_samples\": {" + invalid + "},\n";
  report += "    \"file_warnings\": " + std::to_string(contents.warnings.size()) + "\n  }";

  std::string json = evaluation::to_json(summary);
  json.erase(json.rfind('}'));
  while (!json.empty() && json.back() == '\n') json.pop_back();
  return json + ",\n  \"report\": " + report + "\n}\n";
}

void write_file(const fs::path& path, const std::string& text) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  const bool ok = file != nullptr && std::fwrite(text.data(), 1, text.size(), file) == text.size();
  if (file == nullptr || std::fclose(file) != 0 || !ok) {
    throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
  }
}

// Runs the plots script (its #! line names Debian's python3) and waits for it.
void run_plots(const Options& o, const fs::path& summary_path) {
  const fs::path script = fs::canonical("/proc/self/exe").parent_path() / kPlotsScript;
  if (access(script.c_str(), X_OK) != 0) throw std::runtime_error(script.string() + ": plots script not found");
  std::vector<std::string> args = {script.string(), o.out.string(), "--summary", summary_path.string()};
  std::vector<char*> argv;
  for (auto& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (child == 0) {
    execv(argv[0], argv.data());
    std::fprintf(stderr, "cannot run %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(script.filename().string() + " failed (" +
                             (WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status))
                                                : "signal " + std::to_string(WTERMSIG(status))) +
                             "); summary.json and the CSV files are in " + o.out.string());
  }
}

int report_main(const runtime::CommandLine& cl) {
  Options o = parse(cl);
  mcap::Reader reader(o.input.string());
  report::check_topics(reader);
  fs::create_directories(o.out);
  if (!o.rate_given) {
    mcap::Reader rate_reader(o.input.string());
    RateSink rate_sink;
    report::read_recording(rate_reader, rate_sink);
    if (const auto rate = rate_sink.rate_hz()) o.evaluation.rate_hz = *rate;
    GROOVE_LOG_INFO("HAL rate %.3f Hz (%s)", o.evaluation.rate_hz,
                    rate_sink.rate_hz() ? "from the hal/state stamps of the recording" : "default: too few hal/state samples");
  }

  // The evaluator keeps a few hundred samples per stream: on the heap.
  auto evaluator = std::make_unique<evaluation::RunEvaluator>(o.evaluation);
  report::TimeSeries series(o.out, o.evaluation.rate_hz, o.stride);
  ReportSink sink(*evaluator, series);
  const report::RecordingContents contents = report::read_recording(reader, sink);
  if (runtime::shutdown_requested()) throw std::runtime_error("interrupted");
  for (const auto& warning : contents.warnings) GROOVE_LOG_WARN("%s: %s", o.input.c_str(), warning.c_str());
  if (contents.topics.at("sim/ground_truth").messages == 0) {
    throw std::runtime_error(o.input.string() + ": no sim/ground_truth sample to judge the run by");
  }
  const auto files = series.finish();

  const evaluation::Summary s = evaluator->summary();
  const fs::path summary_path = o.out / "summary.json";
  write_file(summary_path, summary_json(s, o, contents));
  GROOVE_LOG_INFO("%s: %llu ticks, %.3f s sim; fell %s; distance %.3f m; max stance slip %.2f mm (%s); GRFs inside "
                  "the pyramids %.2f %% (min margin %.2f N); actual loaded stance forces inside the controller's cone %.2f %%, "
                  "inside the true cone %.2f %%, largest |f_t|/f_n %.3f; slip from touch-down %.2f mm; max CoM error "
                  "%.2f mm; feedback ratio %.1f %%; QP median "
                  "%.1f us, p99 %.1f us; hal/state -> wbc/command latency median %.1f us, p99 %.1f us",
                  o.input.filename().c_str(), static_cast<unsigned long long>(s.ticks), s.sim_time_s,
                  s.fell ? "yes" : "no", s.distance_m, s.max_stance_slip_m * 1e3, s.max_slip_foot.c_str(),
                  s.grf_inside_percent, s.min_friction_margin_N, s.actual_grf.in_controller_cone_percent,
                  s.actual_grf.in_true_cone_percent, s.actual_grf.max_friction_ratio,
                  s.max_stance_slip_from_touchdown_m * 1e3, s.max_com_error_m * 1e3, 100.0 * s.feedback_ratio,
                  s.qp_solve_time_us.median, s.qp_solve_time_us.p99, s.latency_us.median, s.latency_us.p99);

  run_plots(o, summary_path);
  GROOVE_LOG_INFO("wrote %s: summary.json, %zu CSV files, the plots and report.html", o.out.c_str(), files.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using groove::runtime::OptionKind;
  return groove::runtime::run_main(
      "groove-report", argc, argv,
      "groove-report FILE.mcap [--out DIR] [--rate HZ] [--settle-s S] [--stride N]\n"
      "  Judges a recorded simulated run (topics sim/ground_truth, planner/reference, wbc/grf, wbc/command, hal/state;\n"
      "  estimator/state when present) and writes summary.json, CSV time series, PNG plots and report.html into DIR.",
      {{"out", OptionKind::kValue, "output folder (default: the recording's folder)"},
       {"rate", OptionKind::kValue, "HAL tick rate of the recorded run, Hz (default: from its hal/state stamps)"},
       {"settle-s", OptionKind::kValue, "sim time after which the figures are judged, s (1)"},
       {"stride", OptionKind::kValue, "write every N-th tick to the plotted CSV files (1; qp.csv is never decimated)"}},
      report_main);
}
