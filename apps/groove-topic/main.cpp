// groove-topic: inspect a running groove system and keep recordings, like `ros2 topic` and
// `ros2 bag`. Subcommands list, echo, hz (live, over DDS) and record, replay, info (MCAP files).
// The tool knows groove's types from the generated code; foreign topics are listed and measured
// but not decoded or recorded. See README.md in this folder.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "discovery.hpp"
#include "file_info.hpp"
#include "groove/mcap/cdr.hpp"
#include "groove/mcap/reader.hpp"
#include "groove/runtime/command_line.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/qos.hpp"
#include "groove/runtime/shutdown.hpp"
#include "message_catalog.hpp"
#include "rate_statistics.hpp"
#include "raw_type.hpp"
#include "recorder.hpp"
#include "replayer.hpp"

namespace {

using namespace groove;
using namespace std::chrono_literals;
namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using runtime::CommandLine;
using runtime::UsageError;

constexpr const char* kUsage =
    "groove-topic COMMAND [arguments] [options]\n"
    "\n"
    "commands:\n"
    "  list [-v] [--wait S]                         topics, types, publishers and subscribers (discovery)\n"
    "  echo TOPIC [--once] [--field PATH] [--json]  samples as YAML documents (or JSON lines)\n"
    "  hz TOPIC [--window N]                        rate, min/max/std dev of the period\n"
    "  record [-o FILE] (TOPIC ... | --all) [--duration S] [--split-size SIZE] [--chunk-size SIZE]\n"
    "  replay FILE [--rate X] [--loop] [--topics TOPIC ...] [--wait-for-subscribers] [--delay S]\n"
    "  info FILE                                    topics, counts, duration of a recording\n"
    "\n"
    "-v, -o FILE and -a stand for --verbose, --output FILE and --all. SIZE takes K, M, G suffixes.\n"
    "echo, hz and record run until SIGINT/SIGTERM or --duration.";

// The options of the subcommands, with the subcommands each applies to.
struct ToolOption {
  runtime::OptionSpec spec;
  std::vector<std::string_view> commands;
};

const std::vector<ToolOption>& tool_options() {
  using runtime::OptionKind;
  static const std::vector<ToolOption> table = {
      {{"verbose", OptionKind::kFlag, "list: participants and each endpoint with its QoS"}, {"list"}},
      {{"wait", OptionKind::kValue, "list: seconds of discovery before printing (default 1.5)"}, {"list"}},
      {{"once", OptionKind::kFlag, "echo: print one sample and exit"}, {"echo"}},
      {{"field", OptionKind::kValue, "echo: print only this field, e.g. header.stamp_ns or joint_position[3]"}, {"echo"}},
      {{"json", OptionKind::kFlag, "echo: one JSON object per line instead of YAML"}, {"echo"}},
      {{"window", OptionKind::kValue, "hz: number of periods the statistics cover (default 10000)"}, {"hz"}},
      {{"duration", OptionKind::kValue, "echo, hz, record: stop after this many seconds"}, {"echo", "hz", "record"}},
      {{"output", OptionKind::kValue, "record: the MCAP file (default groove_<date>_<time>.mcap)"}, {"record"}},
      {{"all", OptionKind::kFlag, "record: every groove topic, and every other topic of a groove type"}, {"record"}},
      {{"split-size", OptionKind::kValue, "record: start a new file (<name>_<n>.mcap) past this size"}, {"record"}},
      {{"chunk-size", OptionKind::kValue, "record: bytes per MCAP chunk (default 1M)"}, {"record"}},
      {{"rate", OptionKind::kValue, "replay: time scale, 2 = twice as fast (default 1)"}, {"replay"}},
      {{"loop", OptionKind::kFlag, "replay: start over at the end until stopped"}, {"replay"}},
      {{"topics", OptionKind::kRepeated, "replay: only these topics (repeat, or list them after it)"}, {"replay"}},
      {{"wait-for-subscribers", OptionKind::kFlag, "replay: start once every topic has a subscriber"}, {"replay"}},
      {{"delay", OptionKind::kValue, "replay: seconds to wait before the first message"}, {"replay"}},
  };
  return table;
}

std::vector<runtime::OptionSpec> options() {
  std::vector<runtime::OptionSpec> specs;
  for (const auto& option : tool_options()) specs.push_back(option.spec);
  return specs;
}

void check_options_apply(const CommandLine& cl, std::string_view command) {
  for (const auto& option : tool_options()) {
    if (cl.has(option.spec.name) &&
        std::find(option.commands.begin(), option.commands.end(), command) == option.commands.end()) {
      throw UsageError("--" + option.spec.name + " does not apply to '" + std::string(command) + "' (see --help)");
    }
  }
}

double positive_number(const CommandLine& cl, const std::string& name, double fallback) {
  const auto text = cl.value(name);
  if (!text) return fallback;
  char* end = nullptr;
  const double value = std::strtod(text->c_str(), &end);
  if (text->empty() || *end != '\0' || !(value > 0.0)) throw UsageError("--" + name + ": '" + *text + "' is not a positive number");
  return value;
}

std::uint64_t byte_size(const CommandLine& cl, const std::string& name, std::uint64_t fallback) {
  const auto text = cl.value(name);
  if (!text) return fallback;
  char* end = nullptr;
  const double value = std::strtod(text->c_str(), &end);
  double scale = 1.0;
  const std::string suffix = end;
  if (suffix == "K" || suffix == "k") scale = 1024.0;
  else if (suffix == "M" || suffix == "m") scale = 1024.0 * 1024.0;
  else if (suffix == "G" || suffix == "g") scale = 1024.0 * 1024.0 * 1024.0;
  else if (!suffix.empty()) throw UsageError("--" + name + ": '" + *text + "' is not a size (e.g. 512K, 100M, 2G)");
  if (text->empty() || !(value > 0.0)) throw UsageError("--" + name + ": '" + *text + "' is not a positive size");
  return static_cast<std::uint64_t>(value * scale);
}

std::chrono::nanoseconds duration_option(const CommandLine& cl) {
  if (!cl.has("duration")) return std::chrono::nanoseconds(0);
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(positive_number(cl, "duration", 1.0)));
}

const std::string& one_argument(const CommandLine& cl, const char* what) {
  if (cl.positionals().size() < 2) throw UsageError(std::string("missing ") + what + " (see --help)");
  if (cl.positionals().size() > 2) throw UsageError("unexpected argument '" + cl.positionals()[2] + "' (see --help)");
  return cl.positionals()[1];
}

// ---- list ---------------------------------------------------------------------------------

int run_list(const CommandLine& cl) {
  if (cl.positionals().size() > 1) throw UsageError("unexpected argument '" + cl.positionals()[1] + "' (see --help)");
  topic::ToolParticipant tool(cl.dds_options(), "groove-topic-list");
  const topic::MessageCatalog catalog;
  runtime::sleep_unless_shutdown(std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(positive_number(cl, "wait", 1.5))));
  const topic::Graph graph = tool.graph();

  struct TopicEntry {
    std::set<std::string> types;
    std::vector<const topic::Endpoint*> publishers, subscribers;
  };
  std::map<std::string, TopicEntry> topics;
  for (const auto& [guid, e] : graph.writers) {
    topics[e.topic].types.insert(e.type_name);
    topics[e.topic].publishers.push_back(&e);
  }
  for (const auto& [guid, e] : graph.readers) {
    topics[e.topic].types.insert(e.type_name);
    topics[e.topic].subscribers.push_back(&e);
  }
  const auto type_text = [&](const std::set<std::string>& types) {
    std::string out;
    for (const auto& t : types) {
      out += (out.empty() ? "" : ", ") + t;
      if (catalog.find_type(t) == nullptr) out += " (foreign: not decodable)";
    }
    return out;
  };
  const auto plural = [](std::size_t n, const char* word) {
    return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
  };

  if (!cl.has("verbose")) {
    for (const auto& [name, entry] : topics) {
      std::printf("%-24s %-36s %s, %s\n", name.c_str(), type_text(entry.types).c_str(),
                  plural(entry.publishers.size(), "publisher").c_str(), plural(entry.subscribers.size(), "subscriber").c_str());
    }
    return 0;
  }
  const auto participant_name = [&](const std::string& prefix) {
    const auto it = graph.participants.find(prefix);
    return it == graph.participants.end() || it->second.empty() ? std::string("(unnamed)") : it->second;
  };
  std::printf("Participants (%zu):\n", graph.participants.size());
  for (const auto& [prefix, name] : graph.participants) std::printf("  %-32s %s\n", name.c_str(), prefix.c_str());
  std::printf("Topics (%zu):\n", topics.size());
  for (const auto& [name, entry] : topics) {
    std::printf("%s\n  type: %s\n", name.c_str(), type_text(entry.types).c_str());
    const auto endpoints = [&](const char* label, const std::vector<const topic::Endpoint*>& list) {
      std::printf("  %s (%zu):\n", label, list.size());
      for (const auto* e : list) {
        std::printf("    %-32s %s, %s  %s\n", participant_name(e->participant).c_str(),
                    e->reliable ? "reliable" : "best-effort", e->transient_local ? "transient-local" : "volatile",
                    e->guid.c_str());
      }
    };
    endpoints("publishers", entry.publishers);
    endpoints("subscribers", entry.subscribers);
  }
  return 0;
}

// ---- echo and hz --------------------------------------------------------------------------

struct ResolvedTopic {
  std::string name;
  std::string type_name;
  const topic::MessageType* type = nullptr;  // nullptr: foreign
  runtime::QosClass qos = runtime::QosClass::kControlStream;
  bool reliable = true;
  bool transient_local = false;
  std::uint32_t max_size = 0;
};

// A groove topic directly; any other topic through discovery (waiting for a writer of it).
std::optional<ResolvedTopic> resolve(topic::ToolParticipant& tool, const topic::MessageCatalog& catalog,
                                     const std::string& name, Clock::time_point deadline) {
  if (const auto* known = catalog.find_topic(name)) {
    const auto* type = catalog.find_type(known->type_name);
    return ResolvedTopic{name, known->type_name, type, known->qos, true, known->qos == runtime::QosClass::kLatched,
                         type->max_serialized_size};
  }
  bool announced = false;
  while (!runtime::shutdown_requested() && Clock::now() < deadline) {
    for (const auto& [guid, writer] : tool.graph().writers) {
      if (writer.topic != name) continue;
      return ResolvedTopic{name, writer.type_name, catalog.find_type(writer.type_name), runtime::QosClass::kControlStream,
                           writer.reliable, writer.transient_local, writer.max_serialized_size};
    }
    if (!announced) GROOVE_LOG_INFO("'%s' is not a groove topic: waiting for a publisher to learn its type", name.c_str());
    announced = true;
    runtime::sleep_unless_shutdown(50ms);
  }
  return std::nullopt;
}

class RawReader {
 public:
  RawReader(runtime::Participant& participant, const ResolvedTopic& t) : participant_(participant) {
    auto& topic = participant.topic(
        t.name, dds::TypeSupport(new topic::RawPubSubType(t.type_name, std::max<std::uint32_t>(t.max_size, 64))));
    subscriber_ = participant.dds().create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    dds::DataReaderQos qos = runtime::reader_qos(t.qos);
    qos.reliability().kind = t.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
    qos.durability().kind = t.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
    if (subscriber_ != nullptr) reader_ = subscriber_->create_datareader(&topic, qos);
    if (reader_ == nullptr) throw std::runtime_error("cannot create a DDS reader for '" + t.name + "'");
  }
  ~RawReader() {
    subscriber_->delete_contained_entities();
    participant_.dds().delete_subscriber(subscriber_);
  }
  RawReader(const RawReader&) = delete;
  RawReader& operator=(const RawReader&) = delete;

  // Next valid sample, waiting up to `timeout`.
  bool take(topic::RawSample& sample, std::chrono::nanoseconds timeout) {
    dds::SampleInfo info;
    while (reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) return true;
    }
    const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(timeout);
    reader_->wait_for_unread_message(eprosima::fastrtps::Duration_t(
        static_cast<std::int32_t>(seconds.count()), static_cast<std::uint32_t>((timeout - seconds).count())));
    while (reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) return true;
    }
    return false;
  }

 private:
  runtime::Participant& participant_;
  dds::Subscriber* subscriber_ = nullptr;
  dds::DataReader* reader_ = nullptr;
};

Clock::time_point end_time(const CommandLine& cl) {
  const auto duration = duration_option(cl);
  return duration.count() > 0 ? Clock::now() + duration : Clock::time_point::max();
}

int run_echo(const CommandLine& cl) {
  const std::string& name = one_argument(cl, "TOPIC");
  const auto until = end_time(cl);
  topic::ToolParticipant tool(cl.dds_options(), "groove-topic-echo");
  const topic::MessageCatalog catalog;
  const auto resolved = resolve(tool, catalog, name, until);
  if (!resolved) return 0;  // stopped before any publisher appeared
  if (resolved->type == nullptr) {
    throw std::runtime_error("topic '" + name + "' has type '" + resolved->type_name +
                             "', which is not one of groove's: groove-topic cannot decode it (hz works)");
  }
  const std::string field = cl.value("field").value_or("");
  if (const std::string problem = mcap::check_field_path(*resolved->type->layout, field); !problem.empty()) {
    throw UsageError("--field: " + problem);
  }
  RawReader reader(tool.participant(), *resolved);
  topic::RawSample sample;
  while (!runtime::shutdown_requested() && Clock::now() < until) {
    if (!reader.take(sample, 100ms)) continue;
    try {
      const mcap::Value value = mcap::decode_cdr(*resolved->type->layout, sample.payload);
      const auto shown = mcap::find_field(value, field);
      if (!shown) {
        GROOVE_LOG_WARN("'%s': this sample has no %s (a shorter sequence)", name.c_str(), field.c_str());
        continue;
      }
      if (cl.has("json")) {
        std::printf("%s\n", mcap::to_json(**shown).c_str());
      } else {
        std::printf("%s---\n", mcap::to_yaml(**shown).c_str());
      }
      std::fflush(stdout);
      if (cl.has("once")) return 0;
    } catch (const mcap::CdrError& error) {
      GROOVE_LOG_WARN("'%s': a sample of %zu bytes cannot be decoded as %s: %s", name.c_str(), sample.payload.size(),
                      resolved->type_name.c_str(), error.what());
    }
  }
  return 0;
}

int run_hz(const CommandLine& cl) {
  const std::string& name = one_argument(cl, "TOPIC");
  const auto until = end_time(cl);
  const double window = positive_number(cl, "window", 10000);
  if (window != static_cast<double>(static_cast<std::size_t>(window))) throw UsageError("--window takes a whole number");
  topic::ToolParticipant tool(cl.dds_options(), "groove-topic-hz");
  const topic::MessageCatalog catalog;
  const auto resolved = resolve(tool, catalog, name, until);
  if (!resolved) return 0;
  RawReader reader(tool.participant(), *resolved);
  topic::RateStatistics statistics(static_cast<std::size_t>(window));
  topic::RawSample sample;
  auto next_print = Clock::now() + 1s;
  std::uint64_t printed_at = 0;
  while (!runtime::shutdown_requested() && Clock::now() < until) {
    if (reader.take(sample, 20ms)) statistics.add(Clock::now());
    if (Clock::now() < next_print) continue;
    next_print += 1s;
    const auto summary = statistics.summary();
    if (!summary || statistics.samples() == printed_at) {
      std::printf("no new messages\n");
    } else {
      std::printf("average rate: %.3f\n\tmin: %.6fs max: %.6fs std dev: %.6fs window: %zu\n", summary->rate_hz,
                  summary->min_period_s, summary->max_period_s, summary->stddev_period_s, summary->periods);
    }
    printed_at = statistics.samples();
    std::fflush(stdout);
  }
  return 0;
}

// ---- record, replay, info -----------------------------------------------------------------

std::string default_output() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char name[64];
  std::strftime(name, sizeof name, "groove_%Y%m%d_%H%M%S.mcap", &local);
  return name;
}

int run_record(const CommandLine& cl) {
  topic::RecorderOptions options;
  options.output = cl.value("output").value_or(default_output());
  for (auto it = cl.positionals().begin() + 1; it != cl.positionals().end(); ++it) {
    if (std::find(options.topics.begin(), options.topics.end(), *it) == options.topics.end()) options.topics.push_back(*it);
  }
  options.all = cl.has("all");
  if (options.all == !options.topics.empty()) throw UsageError("record: name topics or give --all (see --help)");
  options.duration = duration_option(cl);
  options.split_size = byte_size(cl, "split-size", 0);
  options.chunk_size = static_cast<std::size_t>(byte_size(cl, "chunk-size", 1u << 20));

  topic::ToolParticipant tool(cl.dds_options(), "groove-topic-record");
  const topic::MessageCatalog catalog;
  const topic::RecordingReport report = topic::record(tool, catalog, options);

  const double mb = 1e-6 * static_cast<double>(report.file_bytes);
  GROOVE_LOG_INFO("recorded %llu messages on %zu topic(s) in %.1f s into %zu file(s), %.1f MB: %.0f messages/s, "
                  "%.2f MB/s; CPU %.0f%% of one core; dropped %llu",
                  static_cast<unsigned long long>(report.messages), report.topics.size(), report.seconds,
                  report.files.size(), mb, report.seconds > 0 ? static_cast<double>(report.messages) / report.seconds : 0.0,
                  report.seconds > 0 ? mb / report.seconds : 0.0, report.cpu_percent,
                  static_cast<unsigned long long>(report.dropped));
  for (const auto& t : report.topics) {
    GROOVE_LOG_INFO("  %-20s %-32s %8llu messages, dropped %llu (DDS lost %lld, rejected %lld); "
                    "published before the recorder matched: %llu",
                    t.topic.c_str(), t.type_name.c_str(), static_cast<unsigned long long>(t.messages),
                    static_cast<unsigned long long>(t.sequence_gaps), static_cast<long long>(t.dds_lost),
                    static_cast<long long>(t.dds_rejected), static_cast<unsigned long long>(t.published_before_match));
  }
  for (const auto& s : report.skipped) GROOVE_LOG_WARN("  not recorded: %s", s.c_str());
  if (report.dropped > 0) GROOVE_LOG_WARN("%llu samples were dropped", static_cast<unsigned long long>(report.dropped));
  return 0;
}

int run_replay(const CommandLine& cl) {
  topic::ReplayOptions options;
  if (cl.positionals().size() < 2) throw UsageError("missing FILE (see --help)");
  options.file = cl.positionals()[1];
  for (const auto& value : cl.values("topics")) {
    for (std::size_t start = 0; start <= value.size();) {
      const std::size_t comma = std::min(value.find(',', start), value.size());
      if (comma > start) options.topics.push_back(value.substr(start, comma - start));
      start = comma + 1;
    }
  }
  if (cl.positionals().size() > 2) {
    if (!cl.has("topics")) throw UsageError("unexpected argument '" + cl.positionals()[2] + "' (see --help)");
    options.topics.insert(options.topics.end(), cl.positionals().begin() + 2, cl.positionals().end());
  }
  options.rate = positive_number(cl, "rate", 1.0);
  options.loop = cl.has("loop");
  options.wait_for_subscribers = cl.has("wait-for-subscribers");
  if (cl.has("delay")) {
    options.delay = std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(positive_number(cl, "delay", 1.0)));
  }
  runtime::Participant participant(cl.dds_options(), "groove-topic-replay");
  const topic::ReplayReport report = topic::replay(participant, options);
  GROOVE_LOG_INFO("replayed %llu messages on %zu topic(s) in %.2f s (%zu pass%s)%s",
                  static_cast<unsigned long long>(report.messages), report.topics, report.seconds, report.passes,
                  report.passes == 1 ? "" : "es", report.not_written > 0 ? "; some were not written" : "");
  if (report.not_written > 0) {
    GROOVE_LOG_WARN("%llu messages were not written (DDS refused them)", static_cast<unsigned long long>(report.not_written));
    return 1;
  }
  return 0;
}

int run_info(const CommandLine& cl) {
  mcap::Reader reader(one_argument(cl, "FILE"));
  const std::string text = topic::describe_file(reader);
  std::fputs(text.c_str(), stdout);
  for (const auto& warning : reader.warnings()) GROOVE_LOG_WARN("%s: %s", reader.path().c_str(), warning.c_str());
  return 0;
}

// Short options of ros2 topic / ros2 bag, as aliases of the long ones.
std::vector<char*> expand_short_options(int argc, char** argv) {
  static std::string verbose = "--verbose", output = "--output", all = "--all";
  std::vector<char*> out(argv, argv + argc);
  for (auto& argument : out) {
    const std::string_view a = argument;
    if (a == "-v") argument = verbose.data();
    if (a == "-o") argument = output.data();
    if (a == "-a") argument = all.data();
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> arguments = expand_short_options(argc, argv);
  return groove::runtime::run_main(
      "groove-topic", static_cast<int>(arguments.size()), arguments.data(), kUsage, options(),
      [](const CommandLine& cl) {
        if (cl.positionals().empty()) throw UsageError("missing COMMAND (see --help)");
        const std::string& command = cl.positionals()[0];
        check_options_apply(cl, command);
        if (command == "list") return run_list(cl);
        if (command == "echo") return run_echo(cl);
        if (command == "hz") return run_hz(cl);
        if (command == "record") return run_record(cl);
        if (command == "replay") return run_replay(cl);
        if (command == "info") return run_info(cl);
        throw UsageError("unknown command '" + command + "' (list, echo, hz, record, replay, info)");
      });
}
