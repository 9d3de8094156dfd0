// In-process DDS checks of the typed layer: a publisher and a subscriber on the localhost profile.
#include "groove/runtime/pubsub.hpp"

#include <gtest/gtest.h>

#include "groove/runtime/conversions.hpp"

namespace groove::runtime {
namespace {

using namespace std::chrono_literals;

// Each test has a DDS domain of its own: CTest runs test cases in parallel processes.
DdsOptions test_options(std::uint32_t domain_id) {
  DdsOptions options = dds_options_from_environment();
  options.domain_id = domain_id;
  return options;
}

TEST(PubSub, DeliversInOrderWithHeaderFilledByThePublisher) {
  Participant participant(test_options(21), "pubsub-test");
  Publisher<msg::HalState> publisher(participant, topics::kHalState);
  Subscriber<msg::HalState> subscriber(participant, topics::kHalState);
  ASSERT_TRUE(publisher.wait_for_subscribers(1, 10s));
  ASSERT_TRUE(subscriber.wait_for_publishers(1, 10s));
  for (std::uint64_t tick = 0; tick < 20; ++tick) {
    msg::HalState state;
    state.header().tick(tick);
    state.joint_position()[0] = static_cast<double>(tick) * 0.5;
    ASSERT_TRUE(publisher.publish(state));
    ASSERT_TRUE(subscriber.wait(5s));
    msg::HalState received;
    ASSERT_TRUE(subscriber.take(received));
    EXPECT_EQ(received.header().tick(), tick);
    EXPECT_EQ(received.header().sequence_number(), tick);
    EXPECT_EQ(std::string(received.header().source().c_str()), "pubsub-test");
    EXPECT_EQ(received.joint_position()[0], static_cast<double>(tick) * 0.5);
  }
  msg::HalState none;
  EXPECT_FALSE(subscriber.take(none));
}

TEST(PubSub, TakeLatestKeepsTheNewest) {
  Participant participant(test_options(22), "pubsub-latest");
  Publisher<msg::WbcCommand> publisher(participant, topics::kWbcCommand);
  Subscriber<msg::WbcCommand> subscriber(participant, topics::kWbcCommand);
  ASSERT_TRUE(publisher.wait_for_subscribers(1, 10s));
  for (std::uint64_t tick = 0; tick < 5; ++tick) {
    msg::WbcCommand command;
    command.header().tick(tick);
    ASSERT_TRUE(publisher.publish(command));
  }
  msg::WbcCommand latest;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  std::uint64_t newest = 0;
  while (newest != 4 && std::chrono::steady_clock::now() < deadline) {
    if (subscriber.take_latest(latest)) newest = latest.header().tick();
    subscriber.wait(100ms);
  }
  EXPECT_EQ(newest, 4U);
}

// The message of the error creating a participant with `options`, empty if it was created.
std::string creation_error(const DdsOptions& options) {
  try {
    Participant participant(options, "options-test");
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return {};
}

TEST(Participant, UnknownProfileIsAClearError) {
  DdsOptions options = test_options(23);
  options.profile = "no_such_profile";
  EXPECT_NE(creation_error(options).find("no participant profile named 'no_such_profile'"), std::string::npos);
  options = test_options(23);
  options.profiles_file = "/nonexistent/profiles.xml";
  EXPECT_THROW(Participant(options, "bad-file"), std::runtime_error);
}

TEST(Participant, FastDdsLogLevelIsCheckedByName) {
  DdsOptions options = test_options(23);
  options.fastdds_log = "verbose";
  const std::string error = creation_error(options);
  EXPECT_NE(error.find("GROOVE_DDS_LOG: 'verbose' is not a Fast DDS log level"), std::string::npos) << error;
  options.fastdds_log = "warning";
  EXPECT_EQ(creation_error(options), "");
  options.fastdds_log = "error";
  EXPECT_EQ(creation_error(options), "");
}

}  // namespace
}  // namespace groove::runtime

namespace groove::runtime {
namespace {

TEST(Participant, InterfaceNamesResolveToTheirIpv4Address) {
  EXPECT_EQ(interface_ipv4_address("lo"), "127.0.0.1");
  EXPECT_THROW(interface_ipv4_address("no-such-if0"), std::runtime_error);
}

}  // namespace
}  // namespace groove::runtime
