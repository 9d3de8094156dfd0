#include "groove/launch/supervisor.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

namespace groove::launch {
namespace {

// The scheduling policy the child runs with, read by the child itself from /proc/self/stat
// (field 41: 0 = SCHED_OTHER, 1 = SCHED_FIFO), and whatever else it printed.
std::string child_output(int realtime_priority) {
  const auto dir = std::filesystem::temp_directory_path() / ("groove_supervisor_test_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  {
    Supervisor supervisor(dir.string());
    supervisor.start("probe", "/bin/sh", {"-c", "awk '{print \"policy \" $41}' /proc/self/stat"}, {}, realtime_priority);
    bool ended = false;
    for (int i = 0; i < 200 && !ended; ++i) ended = !supervisor.poll(std::chrono::milliseconds(50)).empty();
    EXPECT_TRUE(ended) << "the probe did not exit";
  }
  std::ifstream log(dir / "probe.log");
  std::stringstream text;
  text << log.rdbuf();
  std::filesystem::remove_all(dir);
  return text.str();
}

TEST(Supervisor, RealtimePriorityGivesTheChildSchedFifoOrSaysWhyNot) {
  const std::string fifo = child_output(10);
  if (geteuid() == 0) {
    EXPECT_NE(fifo.find("policy 1"), std::string::npos) << fifo;
  } else {
    EXPECT_NE(fifo.find("SCHED_FIFO refused"), std::string::npos) << fifo;
    EXPECT_NE(fifo.find("policy 0"), std::string::npos) << fifo;
  }
  const std::string normal = child_output(0);
  EXPECT_NE(normal.find("policy 0"), std::string::npos) << normal;
  EXPECT_EQ(normal.find("refused"), std::string::npos) << normal;
}

}  // namespace
}  // namespace groove::launch
