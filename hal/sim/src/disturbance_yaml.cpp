#include "groove/sim/disturbance_yaml.hpp"

#include <cstring>
#include <limits>

#include "groove/config/yaml_reader.hpp"

namespace groove::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<ScheduledDisturbance> build(const YAML::Node& root, std::string_view source) {
  const config::YamlReader r{std::string(source)};
  if (!root.IsDefined() || root.IsNull()) r.fail(root, "", "the file is empty");
  r.only_keys(root, "", {"disturbances"});
  const YAML::Node list = r.required(root, "", "disturbances");
  if (!list.IsSequence()) r.fail(list, "disturbances", "value '" + config::value_text(list) + "' is not a list");
  std::vector<ScheduledDisturbance> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    const std::string path = config::YamlReader::item("disturbances", i);
    r.only_keys(item, path, {"body", "start_s", "duration_s", "force", "torque"});
    ScheduledDisturbance d;
    const YAML::Node body = r.required(item, path, "body");
    if (!body.IsScalar() || body.Scalar().empty() || body.Scalar().size() >= d.disturbance.body.size()) {
      r.fail(body, path + ".body",
             "value '" + config::value_text(body) + "' is not a link name of 1 to " +
                 std::to_string(d.disturbance.body.size() - 1) + " characters");
    }
    std::memcpy(d.disturbance.body.data(), body.Scalar().data(), body.Scalar().size());
    d.start_s = r.number(r.required(item, path, "start_s"), path + ".start_s", {0.0, kInf});
    d.disturbance.duration_s = r.number(r.required(item, path, "duration_s"), path + ".duration_s", {0.0, kInf, true, false});
    d.disturbance.force_W = r.vector3(r.required(item, path, "force"), path + ".force");
    const YAML::Node torque = item["torque"];
    d.disturbance.torque_W = torque.IsDefined() ? r.vector3(torque, path + ".torque") : Eigen::Vector3d::Zero();
    out.push_back(d);
  }
  return out;
}

}  // namespace

std::vector<ScheduledDisturbance> parse_disturbance_yaml(std::string_view text, std::string_view source_name) {
  return build(config::parse_yaml(text, source_name), source_name);
}

std::vector<ScheduledDisturbance> load_disturbance_file(const std::string& path) {
  return parse_disturbance_yaml(config::read_text_file(path, "disturbance file"), path);
}

}  // namespace groove::sim
