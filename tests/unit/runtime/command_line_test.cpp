#include "groove/runtime/command_line.hpp"

#include <fstream>

#include <gtest/gtest.h>

namespace groove::runtime {
namespace {

CommandLine parse(std::vector<std::string> words) {
  std::vector<char*> argv;
  static std::string program = "prog";
  argv.push_back(program.data());
  for (auto& word : words) argv.push_back(word.data());
  return CommandLine(static_cast<int>(argv.size()), argv.data(), "prog [options]",
                     {{"role", OptionKind::kValue, "role"}, {"json", OptionKind::kFlag, "json"}});
}

TEST(CommandLine, ParsesDeclaredOptionsAndPositionals) {
  const auto cl = parse({"file.urdf", "--role", "state", "--json", "--set", "a.b=1", "--set=c=2", "--domain=7"});
  EXPECT_EQ(cl.value("role"), "state");
  EXPECT_TRUE(cl.has("json"));
  EXPECT_EQ(cl.values("set"), (std::vector<std::string>{"a.b=1", "c=2"}));
  EXPECT_EQ(cl.positionals(), (std::vector<std::string>{"file.urdf"}));
  EXPECT_EQ(cl.dds_options().domain_id, 7U);
  EXPECT_NE(cl.help_text().find("--dds-profile"), std::string::npos);
}

TEST(CommandLine, RejectsUnknownAndIncompleteOptions) {
  EXPECT_THROW(parse({"--rol", "x"}), UsageError);
  EXPECT_THROW(parse({"--role"}), UsageError);
  EXPECT_THROW(parse({"--json=1"}), UsageError);
  EXPECT_THROW(parse({"--role", "a", "--role", "b"}), UsageError);
  EXPECT_THROW(parse({"--domain", "999"}).dds_options(), UsageError);
}

TEST(CommandLine, ParametersApplyOverrides) {
  const std::string path = ::testing::TempDir() + "/cl_params.yaml";
  std::ofstream(path) << "a:\n  b: 1\n";
  const auto cl = parse({"--config", path, "--set", "a.b=2.5"});
  EXPECT_DOUBLE_EQ(cl.parameters().get_double("a.b"), 2.5);
  EXPECT_THROW(parse({"--config", path, "--set", "a.c=2"}).parameters(), ParameterError);
  EXPECT_THROW(parse({}).parameters(), UsageError);
}

}  // namespace
}  // namespace groove::runtime
