// topic_load_generator: publishes groove topics at a fixed rate, for the recorder's load test
// and benchmark and for the live tools' tests. Every message object is built once and reused
// (the generated constructors register TypeObjects); per tick only the header changes. Paced by the
// clock like a real-time loop: a tick more than a period late is skipped (and counted) rather
// than published in a burst, so subscribers see the rate, never a pile-up; the closing line says
// how many ticks were published.
//   --rate HZ (default 1000)  --ticks N (default: until SIGINT/SIGTERM)  --topics a,b (default all)
//   --foreign-topic NAME      also publish NAME with a type name groove does not know
//   --wait-subscribers N      start once every topic has N matched subscribers (e.g. the recorder)
//   --wait-for-sigusr1        and once SIGUSR1 arrived: a writer learns of a reader before the
//                             reader learns of the writer, and a volatile reader drops what comes
//                             in between, so a test sends SIGUSR1 when the reader reports its match
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "groove/runtime/command_line.hpp"
#include "groove/runtime/log.hpp"
#include "groove/runtime/pubsub.hpp"
#include "groove/runtime/shutdown.hpp"

namespace {

using namespace groove;
using namespace std::chrono_literals;
namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

class LoadTopic {
 public:
  virtual ~LoadTopic() = default;
  virtual bool publish(std::uint64_t tick, std::uint64_t stamp_ns) = 0;
  virtual int matched() const = 0;
  virtual std::string name() const = 0;
};

// Doubles in every message get tick-independent, non-trivial values once.
template <class Array>
void fill(Array& values, double base) {
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = base + 0.001 * static_cast<double>(i);
}

template <class Message>
class GrooveTopic final : public LoadTopic {
 public:
  GrooveTopic(runtime::Participant& participant, const runtime::TopicSpec<Message>& spec)
      : spec_(spec), publisher_(participant, spec) {
    if constexpr (requires { message_.joint_position(); }) fill(message_.joint_position(), 0.1);
    if constexpr (requires { message_.tau_ff(); }) fill(message_.tau_ff(), 1.5);
    if constexpr (requires { message_.covariance(); }) fill(message_.covariance(), 0.01);
  }
  bool publish(std::uint64_t tick, std::uint64_t stamp_ns) override {
    message_.header().tick(tick);
    message_.header().stamp_ns(stamp_ns);
    return publisher_.publish(message_);
  }
  int matched() const override { return publisher_.matched_subscribers(); }
  std::string name() const override { return std::string(spec_.name); }

 private:
  runtime::TopicSpec<Message> spec_;
  runtime::Publisher<Message> publisher_;
  Message message_;
};

// A topic whose type name no groove tool knows: heartbeats under another name.
class ForeignTopic final : public LoadTopic {
 public:
  ForeignTopic(runtime::Participant& participant, const std::string& name) : participant_(participant), name_(name) {
    auto* type = new msg::HeartbeatPubSubType();
    type->setName("vendor::msg::Blob");
    auto& topic = participant.topic(name, dds::TypeSupport(type));
    publisher_ = participant.dds().create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    writer_ = publisher_->create_datawriter(&topic, runtime::writer_qos(runtime::QosClass::kControlStream));
    if (writer_ == nullptr) throw std::runtime_error("cannot create the writer of " + name);
  }
  ~ForeignTopic() override {
    publisher_->delete_contained_entities();
    participant_.dds().delete_publisher(publisher_);
  }
  bool publish(std::uint64_t tick, std::uint64_t stamp_ns) override {
    message_.header().tick(tick);
    message_.header().stamp_ns(stamp_ns);
    return writer_->write(&message_);
  }
  int matched() const override {
    dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }
  std::string name() const override { return name_; }

 private:
  runtime::Participant& participant_;
  std::string name_;
  dds::Publisher* publisher_ = nullptr;
  dds::DataWriter* writer_ = nullptr;
  msg::Heartbeat message_;
};

std::atomic<bool> g_go{false};
extern "C" void on_go(int) { g_go.store(true); }

bool wanted(const std::vector<std::string>& topics, std::string_view name) {
  return topics.empty() || std::find(topics.begin(), topics.end(), name) != topics.end();
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  for (std::size_t start = 0; start <= list.size();) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    if (comma > start) out.push_back(list.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

template <class Message>
void add(std::vector<std::unique_ptr<LoadTopic>>& out, runtime::Participant& participant,
         const runtime::TopicSpec<Message>& spec, const std::vector<std::string>& topics) {
  if (wanted(topics, spec.name)) out.push_back(std::make_unique<GrooveTopic<Message>>(participant, spec));
}

int run(const runtime::CommandLine& cl) {
  const double rate_hz = std::stod(cl.value("rate").value_or("1000"));
  const long long ticks = std::stoll(cl.value("ticks").value_or("-1"));
  const int wait_subscribers = std::stoi(cl.value("wait-subscribers").value_or("0"));
  const std::vector<std::string> topics = split(cl.value("topics").value_or(""));
  if (!(rate_hz > 0)) throw runtime::UsageError("--rate must be > 0");

  runtime::Participant participant(cl.dds_options(), "topic-load-generator");
  std::vector<std::unique_ptr<LoadTopic>> streams;
  using namespace runtime::topics;
  add(streams, participant, kHalState, topics);
  add(streams, participant, kHalStatus, topics);
  add(streams, participant, kWbcCommand, topics);
  add(streams, participant, kWbcGrf, topics);
  add(streams, participant, kEstimatorState, topics);
  add(streams, participant, kPlannerReference, topics);
  add(streams, participant, kOperatorCommand, topics);
  add(streams, participant, kSystemMode, topics);
  add(streams, participant, kHeartbeat, topics);
  add(streams, participant, kGroundTruth, topics);
  add(streams, participant, kDisturbance, topics);
  if (const auto foreign = cl.value("foreign-topic")) streams.push_back(std::make_unique<ForeignTopic>(participant, *foreign));
  if (streams.empty()) throw runtime::UsageError("--topics selects no groove topic");

  if (cl.has("wait-for-sigusr1")) {
    struct sigaction action {};
    action.sa_handler = on_go;
    sigemptyset(&action.sa_mask);
    sigaction(SIGUSR1, &action, nullptr);
    GROOVE_LOG_INFO("waiting for SIGUSR1");
    while (!g_go.load()) {
      if (runtime::shutdown_requested()) return 130;
      std::this_thread::sleep_for(5ms);
    }
  }
  const auto wait_deadline = Clock::now() + 30s;
  for (const auto& stream : streams) {
    while (stream->matched() < wait_subscribers) {
      if (runtime::shutdown_requested()) return 130;
      if (Clock::now() > wait_deadline) throw std::runtime_error(stream->name() + ": no subscriber within 30 s");
      std::this_thread::sleep_for(5ms);
    }
  }
  GROOVE_LOG_INFO("publishing %zu topic(s) at %.1f Hz", streams.size(), rate_hz);

  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
  const auto start = Clock::now();
  std::uint64_t tick = 0;       // clock ticks elapsed
  std::uint64_t published = 0;  // ticks published
  std::uint64_t skipped = 0;
  std::uint64_t refused = 0;
  while (!runtime::shutdown_requested() && (ticks < 0 || tick < static_cast<std::uint64_t>(ticks))) {
    const auto due = start + period * static_cast<Clock::rep>(tick);
    const auto now = Clock::now();
    if (due > now) {
      std::this_thread::sleep_until(due);
    } else if (now - due > period) {
      ++skipped;
      ++tick;
      continue;
    }
    const auto stamp = static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(period).count()) * tick;
    for (const auto& stream : streams) refused += stream->publish(tick, stamp) ? 0 : 1;
    ++published;
    ++tick;
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  GROOVE_LOG_INFO("load done: published %llu ticks on %zu topics (%llu samples) in %.2f s, %.1f ticks/s; "
                  "%llu ticks skipped (more than a period late); %llu writes refused",
                  static_cast<unsigned long long>(published), streams.size(),
                  static_cast<unsigned long long>(published * streams.size()), seconds,
                  static_cast<double>(published) / seconds, static_cast<unsigned long long>(skipped),
                  static_cast<unsigned long long>(refused));
  // Let the last samples be acknowledged before the writers disappear.
  std::this_thread::sleep_for(300ms);
  return refused == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  using groove::runtime::OptionKind;
  return groove::runtime::run_main(
      "topic-load-generator", argc, argv, "topic_load_generator [--rate HZ] [--ticks N] [--topics a,b] [options]",
      {{"rate", OptionKind::kValue, "ticks per second (default 1000)"},
       {"ticks", OptionKind::kValue, "ticks to publish (default: until stopped)"},
       {"topics", OptionKind::kValue, "comma-separated groove topics (default: all)"},
       {"foreign-topic", OptionKind::kValue, "also publish this topic with a type unknown to groove"},
       {"wait-subscribers", OptionKind::kValue, "start once each topic has this many subscribers"},
       {"wait-for-sigusr1", OptionKind::kFlag, "start once SIGUSR1 arrived (and the subscribers)"}},
      run);
}
