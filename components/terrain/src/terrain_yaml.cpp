#include "groove/terrain/terrain_yaml.hpp"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "yaml_reader.hpp"

namespace groove::terrain {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

using Reader = detail::YamlReader;

double mu(const Reader& r, const YAML::Node& map, const std::string& path, const char* key = "mu") {
  return r.in_range(map, path, key, 0.0, true, std::numeric_limits<double>::max(), true);
}

Eigen::AlignedBox3d bounds(const Reader& r, const YAML::Node& map, const std::string& path) {
  Eigen::AlignedBox3d box = Surface::unbounded();
  const YAML::Node node = map["bounds"];
  if (!node.IsDefined()) return box;
  const std::string bpath = path + ".bounds";
  r.require_map(node, bpath);
  r.reject_unknown_keys(node, bpath, {"x", "y", "z"});
  const char* axes[] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const YAML::Node range = node[axes[a]];
    if (!range.IsDefined()) continue;
    const std::string rpath = bpath + "." + axes[a];
    if (!range.IsSequence() || range.size() != 2) {
      r.fail(range, rpath, "value " + Reader::value_text(range) + " must be a list [min, max]");
    }
    const double lo = r.number_of(range[0], rpath + "[0]");
    const double hi = r.number_of(range[1], rpath + "[1]");
    if (!(lo <= hi)) r.fail(range, rpath, "value " + Reader::value_text(range) + " has min > max");
    box.min()[a] = lo;
    box.max()[a] = hi;
  }
  return box;
}

std::string surface_name(const Reader& r, const YAML::Node& map, const std::string& type, std::size_t index) {
  const YAML::Node node = map["name"];
  if (!node.IsDefined()) return type + "_" + std::to_string(index);
  if (!node.IsScalar() || node.Scalar().empty()) {
    r.fail(node, "surfaces[" + std::to_string(index) + "].name",
           "value " + Reader::value_text(node) + " must be a non-empty string");
  }
  return node.Scalar();
}


void append_surfaces(const Reader& r, const YAML::Node& item, std::size_t index, const WallOverrides& walls,
                     std::vector<Surface>& out, std::vector<std::string>& origin) {
  const std::string path = "surfaces[" + std::to_string(index) + "]";
  r.require_map(item, path);
  const YAML::Node type_node = item["type"];
  if (!type_node.IsDefined()) r.fail(item, path + ".type", "missing required key");
  const std::string type = type_node.IsScalar() ? type_node.Scalar() : "";
  const std::string name = surface_name(r, item, type, index);
  const std::size_t first = out.size();

  if (type == "flat") {
    r.reject_unknown_keys(item, path, {"type", "name", "height", "mu", "bounds"});
    out.push_back(make_flat(name, r.number_or(item, path, "height", 0.0), mu(r, item, path),
                            bounds(r, item, path)));
  } else if (type == "incline") {
    r.reject_unknown_keys(item, path,
                          {"type", "name", "angle_deg", "uphill_azimuth_deg", "point", "mu", "bounds"});
    const double angle = r.in_range(item, path, "angle_deg", 0.0, true, 90.0, false);
    const double azimuth = r.number_or(item, path, "uphill_azimuth_deg", 0.0);
    out.push_back(make_incline(name, angle * kDegToRad, azimuth * kDegToRad,
                               r.vector3(item, path, "point", Eigen::Vector3d::Zero()),
                               mu(r, item, path), bounds(r, item, path)));
  } else if (type == "plane") {
    r.reject_unknown_keys(item, path, {"type", "name", "point", "normal", "mu", "bounds"});
    const Eigen::Vector3d normal = r.vector3(item, path, "normal");
    if (normal.norm() < 1e-9) {
      r.fail(item["normal"], path + ".normal", "value " + Reader::value_text(item["normal"]) +
                                                   " must be a non-zero vector");
    }
    out.push_back(Surface::plane(name, r.vector3(item, path, "point"), normal, mu(r, item, path),
                                 bounds(r, item, path)));
  } else if (type == "vgroove") {
    r.reject_unknown_keys(item, path,
                          {"type", "name", "length", "start_x", "centre_y", "bottom_height",
                           "bottom_width", "bottom_mu", "wall_height", "left_wall", "right_wall"});
    VGrooveSpec g;
    g.name = name;
    g.length_m = r.in_range(item, path, "length", 0.0, false, std::numeric_limits<double>::max(), true);
    g.start_x_m = r.number_or(item, path, "start_x", 0.0);
    g.centre_y_m = r.number_or(item, path, "centre_y", 0.0);
    g.bottom_z_m = r.number_or(item, path, "bottom_height", 0.0);
    g.bottom_width_m =
        r.in_range(item, path, "bottom_width", 0.0, true, std::numeric_limits<double>::max(), true);
    if (g.bottom_width_m > 0.0) {
      g.bottom_mu = mu(r, item, path, "bottom_mu");
    } else if (item["bottom_mu"].IsDefined()) {
      r.fail(item["bottom_mu"], path + ".bottom_mu", "given but bottom_width is 0 (no bottom)");
    }
    g.wall_height_m =
        r.in_range(item, path, "wall_height", 0.0, false, std::numeric_limits<double>::max(), true);
    for (const char* side : {"left_wall", "right_wall"}) {
      const std::string wpath = path + "." + side;
      const YAML::Node wall = item[side];
      if (!wall.IsDefined()) r.fail(item, wpath, "missing required key");
      r.require_map(wall, wpath);
      r.reject_unknown_keys(wall, wpath, {"angle_deg", "mu"});
      VGrooveSpec::Wall& w = std::string_view(side) == "left_wall" ? g.left : g.right;
      w.angle_rad = r.in_range(wall, wpath, "angle_deg", 0.0, false, 90.0, false) * kDegToRad;
      w.mu = mu(r, wall, wpath);
      if (walls.angle_deg > 0.0) w.angle_rad = walls.angle_deg * kDegToRad;
      if (walls.mu > 0.0) w.mu = walls.mu;
    }
    for (Surface& s : make_vgroove(g)) out.push_back(std::move(s));
  } else {
    r.fail(type_node, path + ".type",
           "value " + Reader::value_text(type_node) +
               " is not one of flat, incline, plane, vgroove");
  }
  for (std::size_t i = first; i < out.size(); ++i) origin.push_back(path);
}

Terrain build(const YAML::Node& root, std::string_view source, const WallOverrides& walls) {
  const Reader r(source);
  if (!root.IsDefined() || root.IsNull()) r.fail(root, "(document)", "the file is empty");
  r.require_map(root, "(document)");
  r.reject_unknown_keys(root, "(document)", {"surfaces"});
  const YAML::Node list = root["surfaces"];
  if (!list.IsDefined()) r.fail(root, "surfaces", "missing required key");
  if (!list.IsSequence() || list.size() == 0) {
    r.fail(list, "surfaces", "value " + Reader::value_text(list) + " must be a non-empty list");
  }
  std::vector<Surface> surfaces;
  std::vector<std::string> origin;
  for (std::size_t i = 0; i < list.size(); ++i) {
    try {
      append_surfaces(r, list[i], i, walls, surfaces, origin);
    } catch (const std::invalid_argument& e) {
      r.fail(list[i], "surfaces[" + std::to_string(i) + "]", e.what());
    }
  }
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      if (surfaces[k].name == surfaces[i].name) {
        r.fail(list, origin[i] + ".name",
               "surface name '" + surfaces[i].name + "' is already used by " + origin[k]);
      }
    }
  }
  return Terrain(std::move(surfaces));
}

}  // namespace

Terrain parse_terrain_yaml(std::string_view text, std::string_view source_name, const WallOverrides& walls) {
  if (!(walls.angle_deg >= 0.0 && walls.angle_deg < 90.0) || !(walls.mu >= 0.0 && std::isfinite(walls.mu))) {
    throw std::invalid_argument(std::string(source_name) + ": wall overrides: angle " + std::to_string(walls.angle_deg) +
                                " deg must be in [0, 90), mu " + std::to_string(walls.mu) + " must be >= 0");
  }
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string(source_name) + ": YAML syntax error: " + e.what());
  }
  return build(root, source_name, walls);
}

Terrain load_terrain_file(const std::string& path, const WallOverrides& walls) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open terrain file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_terrain_yaml(text.str(), path, walls);
}

}  // namespace groove::terrain
