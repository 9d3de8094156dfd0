#include "groove/sim/disturbance_yaml.hpp"

#include <cstring>
#include <fstream>
#include <sstream>

#include "yaml_reader.hpp"

namespace groove::sim {

namespace {

constexpr double kMax = std::numeric_limits<double>::max();

std::vector<ScheduledDisturbance> build(const YAML::Node& root, std::string_view source) {
  const detail::YamlReader r(source);
  if (!root.IsDefined() || root.IsNull()) r.fail(root, "(document)", "the file is empty");
  r.require_map(root, "(document)");
  r.reject_unknown_keys(root, "(document)", {"disturbances"});
  const YAML::Node list = root["disturbances"];
  if (!list.IsDefined()) r.fail(root, "disturbances", "missing required key");
  if (!list.IsSequence()) {
    r.fail(list, "disturbances", "value " + detail::YamlReader::value_text(list) + " must be a list");
  }
  std::vector<ScheduledDisturbance> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    const std::string path = "disturbances[" + std::to_string(i) + "]";
    r.require_map(item, path);
    r.reject_unknown_keys(item, path, {"body", "start_s", "duration_s", "force", "torque"});
    ScheduledDisturbance d;
    const YAML::Node body = item["body"];
    if (!body.IsDefined()) r.fail(item, path + ".body", "missing required key");
    if (!body.IsScalar() || body.Scalar().empty() || body.Scalar().size() >= d.disturbance.body.size()) {
      r.fail(body, path + ".body",
             "value " + detail::YamlReader::value_text(body) + " must be a link name of 1 to " +
                 std::to_string(d.disturbance.body.size() - 1) + " characters");
    }
    std::memcpy(d.disturbance.body.data(), body.Scalar().data(), body.Scalar().size());
    d.start_s = r.in_range(item, path, "start_s", 0.0, true, kMax, true);
    d.disturbance.duration_s = r.in_range(item, path, "duration_s", 0.0, false, kMax, true);
    d.disturbance.force_W = r.vector3(item, path, "force");
    d.disturbance.torque_W = r.vector3(item, path, "torque", Eigen::Vector3d::Zero());
    out.push_back(d);
  }
  return out;
}

}  // namespace

std::vector<ScheduledDisturbance> parse_disturbance_yaml(std::string_view text, std::string_view source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string(source_name) + ": YAML syntax error: " + e.what());
  }
  return build(root, source_name);
}

std::vector<ScheduledDisturbance> load_disturbance_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open disturbance file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_disturbance_yaml(text.str(), path);
}

}  // namespace groove::sim
