#include "groove/runtime/command_line.hpp"

#include <cstdio>
#include <cstdlib>

#include "groove/runtime/log.hpp"
#include "groove/runtime/shutdown.hpp"

namespace groove::runtime {
namespace {

std::vector<OptionSpec> common_options() {
  return {
      {"help", OptionKind::kFlag, "print this help and exit"},
      {"config", OptionKind::kValue, "parameter file (YAML)"},
      {"set", OptionKind::kRepeated, "override a parameter: --set key=value (repeatable)"},
      {"domain", OptionKind::kValue, "DDS domain id (default: $GROOVE_DOMAIN_ID or 0)"},
      {"dds-profile", OptionKind::kValue,
       "DDS participant profile (default: $GROOVE_DDS_PROFILE or groove_localhost)"},
      {"dds-profiles-file", OptionKind::kValue,
       "DDS XML profiles file (default: $GROOVE_DDS_PROFILES_FILE or deploy/dds/localhost.xml)"},
      {"dds-interface", OptionKind::kValue,
       "bind the profile's UDPv4 transports to this network interface (default: $GROOVE_DDS_INTERFACE)"},
      {"dds-security-dir", OptionKind::kValue,
       "turn DDS Security on with the artefacts of deploy/security/make-pki.sh ($GROOVE_DDS_SECURITY_DIR)"},
      {"dds-identity", OptionKind::kValue, "this process's identity in the security folder ($GROOVE_DDS_IDENTITY)"},
  };
}

}  // namespace

CommandLine::CommandLine(int argc, char** argv, std::string usage, std::vector<OptionSpec> specific)
    : usage_(std::move(usage)), specs_(std::move(specific)) {
  for (auto& spec : common_options()) specs_.push_back(std::move(spec));
  for (int i = 1; i < argc; ++i) {
    const std::string_view argument = argv[i];
    if (argument.substr(0, 2) != "--" || argument.size() == 2) {
      positionals_.emplace_back(argument);
      continue;
    }
    std::string_view name = argument.substr(2);
    std::optional<std::string> inline_value;
    if (const auto equals = name.find('='); equals != std::string_view::npos) {
      inline_value = std::string(name.substr(equals + 1));
      name = name.substr(0, equals);
    }
    const OptionSpec* spec = nullptr;
    for (const auto& candidate : specs_) {
      if (candidate.name == name) spec = &candidate;
    }
    if (spec == nullptr) throw UsageError("unknown option --" + std::string(name) + " (see --help)");
    auto& slot = given_[spec->name];
    if (spec->kind == OptionKind::kFlag) {
      if (inline_value) throw UsageError("option --" + spec->name + " takes no value");
      slot.emplace_back();
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= argc) throw UsageError("option --" + spec->name + " needs a value");
      inline_value = argv[++i];
    }
    if (spec->kind == OptionKind::kValue && !slot.empty()) {
      throw UsageError("option --" + spec->name + " given twice");
    }
    slot.push_back(*inline_value);
  }
}

std::string CommandLine::help_text() const {
  std::string text = "usage: " + usage_ + "\n\noptions:\n";
  for (const auto& spec : specs_) {
    std::string left = "  --" + spec.name + (spec.kind == OptionKind::kFlag ? "" : " VALUE");
    if (left.size() < 30) left.resize(30, ' ');
    text += left + " " + spec.help + "\n";
  }
  return text;
}

bool CommandLine::has(std::string_view name) const { return given_.find(name) != given_.end(); }

std::optional<std::string> CommandLine::value(std::string_view name) const {
  const auto it = given_.find(name);
  if (it == given_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> CommandLine::values(std::string_view name) const {
  const auto it = given_.find(name);
  return it == given_.end() ? std::vector<std::string>{} : it->second;
}

DdsOptions CommandLine::dds_options() const {
  DdsOptions options = dds_options_from_environment();
  if (const auto domain = value("domain")) {
    char* end = nullptr;
    const unsigned long id = std::strtoul(domain->c_str(), &end, 10);
    if (domain->empty() || *end != '\0' || id > 232) {
      throw UsageError("--domain: '" + *domain + "' is not a DDS domain id (0..232)");
    }
    options.domain_id = static_cast<std::uint32_t>(id);
  }
  if (const auto profile = value("dds-profile")) options.profile = *profile;
  if (const auto file = value("dds-profiles-file")) options.profiles_file = *file;
  if (const auto interface_name = value("dds-interface")) options.interface_name = *interface_name;
  if (const auto directory = value("dds-security-dir")) options.security_dir = *directory;
  if (const auto identity = value("dds-identity")) options.identity = *identity;
  return options;
}

Parameters CommandLine::parameters() const {
  const auto file = value("config");
  if (!file) throw UsageError("--config FILE is required (see --help)");
  Parameters parameters = Parameters::load(*file);
  for (const auto& assignment : values("set")) parameters.apply_override(assignment);
  return parameters;
}

int run_main(std::string_view process_name, int argc, char** argv, std::string usage,
             std::vector<OptionSpec> options, const std::function<int(const CommandLine&)>& body) {
  set_log_identity(process_name);
  install_shutdown_handlers();
  try {
    const CommandLine command_line(argc, argv, std::move(usage), std::move(options));
    if (command_line.help_requested()) {
      std::fputs(command_line.help_text().c_str(), stdout);
      return 0;
    }
    return body(command_line);
  } catch (const std::exception& error) {
    GROOVE_LOG_ERROR("%s", error.what());
    return 1;
  }
}

}  // namespace groove::runtime
