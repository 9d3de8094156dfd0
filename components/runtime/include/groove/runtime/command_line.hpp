#pragma once
// The command line of every groove executable: declared options, --help, the common DDS and
// parameter options, and one error path (a single log line, exit code 1) for anything thrown
// during set-up.

#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "groove/runtime/participant.hpp"
#include "groove/runtime/parameters.hpp"

namespace groove::runtime {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class OptionKind { kFlag, kValue, kRepeated };

struct OptionSpec {
  std::string name;       // without the leading "--"
  OptionKind kind;
  std::string help;
};

class CommandLine {
 public:
  // Adds the common options (--help, --config, --set, --domain, --dds-profile, --dds-profiles-file)
  // to `specific`. Throws UsageError on an unknown option or a missing value.
  CommandLine(int argc, char** argv, std::string usage, std::vector<OptionSpec> specific);

  bool help_requested() const { return has("help"); }
  std::string help_text() const;

  bool has(std::string_view name) const;
  std::optional<std::string> value(std::string_view name) const;
  std::vector<std::string> values(std::string_view name) const;
  const std::vector<std::string>& positionals() const { return positionals_; }

  // DDS options: command line over environment over the localhost default.
  DdsOptions dds_options() const;
  // --config FILE with every --set key=value applied; throws when --config is missing.
  Parameters parameters() const;

 private:
  std::string usage_;
  std::vector<OptionSpec> specs_;
  std::map<std::string, std::vector<std::string>, std::less<>> given_;
  std::vector<std::string> positionals_;
};

// Runs `body` with the identity set for logging and the shutdown handlers installed; any exception
// becomes one ERROR line and exit code 1; --help prints the help text and exits 0.
int run_main(std::string_view process_name, int argc, char** argv, std::string usage,
             std::vector<OptionSpec> options, const std::function<int(const CommandLine&)>& body);

}  // namespace groove::runtime
