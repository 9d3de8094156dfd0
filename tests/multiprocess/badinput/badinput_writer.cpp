// badinput_writer: a publisher of what no groove process may act on, for run_badinput.sh.
//
//   badinput_writer malformed --corpus DIR [--duration-s S] [--rate-hz R]
//       CDR payloads that do not deserialize, on every input topic of every component (wbc/command,
//       system/mode, sim/disturbance; hal/state, planner/reference; estimator/state,
//       operator/command, hal/status), R per topic and second for S seconds (defaults 3 s, 100 Hz),
//       in turn: a valid sample cut in half, the same sample with an unknown encapsulation, and
//       the fuzzer's regression inputs in DIR (tests/fuzz/msgs/corpus/: first byte the type in
//       runtime::topics order, then the payload) for the topics they belong to.
//   badinput_writer push [--count N] [--readers R]
//       N (default 3) valid sim/disturbance requests, each a push the robot could not stand
//       (2000 N sideways on the trunk for 0.5 s), for the bridge's fault injection to corrupt,
//       once R readers (default 1: the bridge; a recorder is one more) are matched.
//
// The samples go out as raw bytes (groove-topic's RawPubSubType), as from a foreign or broken
// publisher, on the DDS domain and profile of the environment (GROOVE_DOMAIN_ID, ...). Prints
// `TOPIC: N written` per topic; exit 1 when a topic finds too few readers within 20 s or the
// readers did not acknowledge what was written.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include "groove/runtime/conversions.hpp"
#include "groove/runtime/pubsub.hpp"
#include "groove/runtime/shutdown.hpp"
#include "raw_type.hpp"

namespace {

using namespace groove;
using namespace std::chrono_literals;
namespace dds = eprosima::fastdds::dds;
using Bytes = std::vector<std::uint8_t>;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "badinput_writer: %s\n", what.c_str());
  std::exit(1);
}

template <class Message>
Bytes serialize(Message message) {
  typename runtime::PubSubTypeOf<Message>::type type_support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type_support.m_typeSize);
  if (!type_support.serialize(&message, &payload)) fail(std::string("cannot serialize a ") + type_support.getName());
  return {payload.data, payload.data + payload.length};
}

// One topic's raw writer and the payloads it sends in turn.
class RawTopicWriter {
 public:
  template <class Message>
  RawTopicWriter(runtime::Participant& participant, const runtime::TopicSpec<Message>& spec, std::vector<Bytes> payloads)
      : name_(spec.name), payloads_(std::move(payloads)) {
    const typename runtime::PubSubTypeOf<Message>::type groove_type;
    auto& topic = participant.topic(std::string(spec.name),
                                    dds::TypeSupport(new topic::RawPubSubType(groove_type.getName(), groove_type.m_typeSize)));
    publisher_ = participant.dds().create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    if (publisher_ != nullptr) writer_ = publisher_->create_datawriter(&topic, runtime::writer_qos(spec.qos));
    if (writer_ == nullptr) fail("cannot create a writer for " + name_);
  }

  const std::string& name() const { return name_; }
  int matched() const {
    dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }
  void write_next() {
    topic::RawSample sample{payloads_[written_ % payloads_.size()]};
    if (!writer_->write(&sample)) fail(name_ + ": write refused");
    ++written_;
  }
  bool acknowledged(std::chrono::seconds timeout) {
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(timeout.count()), 0)) ==
           ReturnCode_t::RETCODE_OK;
  }
  std::uint64_t written() const { return written_; }

 private:
  std::string name_;
  std::vector<Bytes> payloads_;
  dds::Publisher* publisher_ = nullptr;
  dds::DataWriter* writer_ = nullptr;
  std::uint64_t written_ = 0;
};

// The payloads of `Message` that do not deserialize: `valid` cut in half, `valid` with an unknown
// encapsulation (representation identifier 0x007f), and the corpus inputs of type `index`.
std::vector<Bytes> malformed(const Bytes& valid, int index, const std::vector<Bytes>& corpus) {
  Bytes cut(valid.begin(), valid.begin() + static_cast<std::ptrdiff_t>(valid.size() / 2));
  Bytes unknown = valid;
  unknown[1] = 0x7f;
  std::vector<Bytes> out{cut, unknown};
  for (const Bytes& input : corpus) {
    if (!input.empty() && input[0] % 11 == index) out.emplace_back(input.begin() + 1, input.end());
  }
  return out;
}

double option(int argc, char** argv, const char* name, double fallback) {
  for (int i = 2; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == name) return std::strtod(argv[i + 1], nullptr);
  }
  return fallback;
}

std::string text_option(int argc, char** argv, const char* name) {
  for (int i = 2; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == name) return argv[i + 1];
  }
  return {};
}

std::vector<Bytes> read_corpus(const std::string& folder) {
  if (folder.empty() || !std::filesystem::is_directory(folder)) fail("--corpus: '" + folder + "' is not a folder");
  std::vector<Bytes> inputs;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    std::ifstream file(entry.path(), std::ios::binary);
    inputs.emplace_back(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  }
  return inputs;
}

void wait_matched(std::vector<std::unique_ptr<RawTopicWriter>>& writers, int readers) {
  for (auto& writer : writers) {
    if (!runtime::detail::poll_until([&] { return writer->matched() >= readers; }, 20s)) {
      fail(writer->name() + ": fewer than " + std::to_string(readers) + " readers within 20 s");
    }
  }
}

void finish(std::vector<std::unique_ptr<RawTopicWriter>>& writers) {
  bool all = true;
  for (auto& writer : writers) {
    const bool acknowledged = writer->acknowledged(10s);
    std::printf("%s: %llu written%s\n", writer->name().c_str(), static_cast<unsigned long long>(writer->written()),
                acknowledged ? "" : ", not acknowledged");
    all = all && acknowledged;
  }
  std::fflush(stdout);
  if (!all) std::exit(1);
}

int write_malformed(runtime::Participant& participant, int argc, char** argv) {
  namespace topics = runtime::topics;
  const std::vector<Bytes> corpus = read_corpus(text_option(argc, argv, "--corpus"));
  const double duration_s = option(argc, argv, "--duration-s", 3.0);
  const double rate_hz = option(argc, argv, "--rate-hz", 100.0);
  if (!(duration_s > 0.0 && rate_hz > 0.0)) fail("--duration-s and --rate-hz must be > 0");
  // Indices in runtime::topics order, as the fuzz corpus names its types.
  std::vector<std::unique_ptr<RawTopicWriter>> writers;
  writers.push_back(std::make_unique<RawTopicWriter>(participant, topics::kHalState, malformed(serialize(msg::HalState{}), 0, corpus)));
  writers.push_back(std::make_unique<RawTopicWriter>(participant, topics::kHalStatus, malformed(serialize(msg::HalStatus{}), 1, corpus)));
  writers.push_back(std::make_unique<RawTopicWriter>(participant, topics::kWbcCommand, malformed(serialize(msg::WbcCommand{}), 2, corpus)));
  writers.push_back(std::make_unique<RawTopicWriter>(participant, topics::kEstimatorState,
                                                     malformed(serialize(msg::EstimatorState{}), 4, corpus)));
  writers.push_back(std::make_unique<RawTopicWriter>(participant, topics::kPlannerReference,
                                                     malformed(serialize(msg::PlannerReference{}), 5, corpus)));
  writers.push_back(std::make_unique<RawTopicWriter>(participant, topics::kOperatorCommand,
                                                     malformed(serialize(msg::OperatorCommand{}), 6, corpus)));
  writers.push_back(std::make_unique<RawTopicWriter>(participant, topics::kSystemMode, malformed(serialize(msg::ModeRequest{}), 7, corpus)));
  writers.push_back(std::make_unique<RawTopicWriter>(participant, topics::kDisturbance, malformed(serialize(msg::Disturbance{}), 10, corpus)));
  wait_matched(writers, 1);
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
  const auto rounds = static_cast<long>(duration_s * rate_hz);
  auto next = std::chrono::steady_clock::now();
  for (long round = 0; round < rounds && !runtime::shutdown_requested(); ++round) {
    for (auto& writer : writers) writer->write_next();
    next += period;
    std::this_thread::sleep_until(next);
  }
  finish(writers);
  return 0;
}

int write_pushes(runtime::Participant& participant, int argc, char** argv) {
  const auto count = static_cast<long>(option(argc, argv, "--count", 3.0));
  const auto readers = static_cast<int>(option(argc, argv, "--readers", 1.0));
  if (count < 1 || readers < 1) fail("--count and --readers must be >= 1");
  Disturbance push;
  std::snprintf(push.body.data(), push.body.size(), "trunk");
  push.force_W = Eigen::Vector3d(0.0, 2000.0, 0.0);
  push.duration_s = 0.5;
  msg::Disturbance message;
  runtime::to_msg(push, message);
  message.header().source("badinput_writer");
  std::vector<std::unique_ptr<RawTopicWriter>> writers;
  writers.push_back(std::make_unique<RawTopicWriter>(participant, runtime::topics::kDisturbance,
                                                     std::vector<Bytes>{serialize(message)}));
  wait_matched(writers, readers);
  for (long i = 0; i < count; ++i) {
    writers[0]->write_next();
    std::this_thread::sleep_for(100ms);
  }
  finish(writers);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string usage = "usage: badinput_writer malformed --corpus DIR [--duration-s S] [--rate-hz R] | push [--count N] [--readers R]";
  if (argc < 2) fail(usage);
  const std::string what = argv[1];
  if (what != "malformed" && what != "push") fail(usage);
  runtime::install_shutdown_handlers();
  runtime::Participant participant(runtime::dds_options_from_environment(), "badinput_writer");
  return what == "malformed" ? write_malformed(participant, argc, argv) : write_pushes(participant, argc, argv);
}
