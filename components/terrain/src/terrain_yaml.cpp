#include "groove/terrain/terrain_yaml.hpp"

#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "groove/config/yaml_reader.hpp"

namespace groove::terrain {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
const config::Interval kMu{0.0, kInf};                       // [0, inf]
const config::Interval kPositive{0.0, kInf, true, false};    // (0, inf]

using config::value_text;
using Reader = config::YamlReader;

double mu(const Reader& r, const YAML::Node& map, const std::string& path, const char* key = "mu") {
  return r.number(r.required(map, path, key), Reader::child(path, key), kMu);
}

Eigen::AlignedBox3d bounds(const Reader& r, const YAML::Node& map, const std::string& path) {
  Eigen::AlignedBox3d box = Surface::unbounded();
  const YAML::Node node = map["bounds"];
  if (!node.IsDefined()) return box;
  const std::string bpath = path + ".bounds";
  r.only_keys(node, bpath, {"x", "y", "z"});
  const char* axes[] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const YAML::Node range = node[axes[a]];
    if (!range.IsDefined()) continue;
    const std::string rpath = bpath + "." + axes[a];
    if (!range.IsSequence() || range.size() != 2) {
      r.fail(range, rpath, "value '" + value_text(range) + "' is not a list [min, max]");
    }
    const double lo = r.number(range[0], Reader::item(rpath, 0));
    const double hi = r.number(range[1], Reader::item(rpath, 1));
    if (!(lo <= hi)) r.fail(range, rpath, "value '" + value_text(range) + "' has min > max");
    box.min()[a] = lo;
    box.max()[a] = hi;
  }
  return box;
}

std::string surface_name(const Reader& r, const YAML::Node& map, const std::string& type, std::size_t index) {
  const YAML::Node node = map["name"];
  if (!node.IsDefined()) return type + "_" + std::to_string(index);
  return r.non_empty_string(node, Reader::item("surfaces", index) + ".name");
}

void append_surfaces(const Reader& r, const YAML::Node& item, std::size_t index, const WallOverrides& walls,
                     std::vector<Surface>& out, std::vector<std::string>& origin) {
  const std::string path = Reader::item("surfaces", index);
  r.require_map(item, path);
  const YAML::Node type_node = r.required(item, path, "type");
  const std::string type = type_node.IsScalar() ? type_node.Scalar() : "";
  const std::string name = surface_name(r, item, type, index);
  const std::size_t first = out.size();

  if (type == "flat") {
    r.only_keys(item, path, {"type", "name", "height", "mu", "bounds"});
    out.push_back(make_flat(name, r.number_or(item, path, "height", 0.0), mu(r, item, path), bounds(r, item, path)));
  } else if (type == "incline") {
    r.only_keys(item, path, {"type", "name", "angle_deg", "uphill_azimuth_deg", "point", "mu", "bounds"});
    const double angle = r.number(r.required(item, path, "angle_deg"), path + ".angle_deg", {0.0, 90.0, false, true});
    const double azimuth = r.number_or(item, path, "uphill_azimuth_deg", 0.0);
    const YAML::Node point = item["point"];
    out.push_back(make_incline(name, angle * kDegToRad, azimuth * kDegToRad,
                               point.IsDefined() ? r.vector3(point, path + ".point") : Eigen::Vector3d::Zero(),
                               mu(r, item, path), bounds(r, item, path)));
  } else if (type == "plane") {
    r.only_keys(item, path, {"type", "name", "point", "normal", "mu", "bounds"});
    const YAML::Node normal_node = r.required(item, path, "normal");
    const Eigen::Vector3d normal = r.vector3(normal_node, path + ".normal");
    if (normal.norm() < 1e-9) {
      r.fail(normal_node, path + ".normal", "value '" + value_text(normal_node) + "' is not a non-zero vector");
    }
    out.push_back(Surface::plane(name, r.vector3(r.required(item, path, "point"), path + ".point"), normal,
                                 mu(r, item, path), bounds(r, item, path)));
  } else if (type == "vgroove") {
    r.only_keys(item, path,
                {"type", "name", "length", "start_x", "centre_y", "bottom_height", "bottom_width", "bottom_mu",
                 "wall_height", "left_wall", "right_wall"});
    VGrooveSpec g;
    g.name = name;
    g.length_m = r.number(r.required(item, path, "length"), path + ".length", kPositive);
    g.start_x_m = r.number_or(item, path, "start_x", 0.0);
    g.centre_y_m = r.number_or(item, path, "centre_y", 0.0);
    g.bottom_z_m = r.number_or(item, path, "bottom_height", 0.0);
    g.bottom_width_m = r.number(r.required(item, path, "bottom_width"), path + ".bottom_width", kMu);
    if (g.bottom_width_m > 0.0) {
      g.bottom_mu = mu(r, item, path, "bottom_mu");
    } else if (item["bottom_mu"].IsDefined()) {
      r.fail(item["bottom_mu"], path + ".bottom_mu", "given but bottom_width is 0 (no bottom)");
    }
    g.wall_height_m = r.number(r.required(item, path, "wall_height"), path + ".wall_height", kPositive);
    for (const char* side : {"left_wall", "right_wall"}) {
      const std::string wpath = path + "." + side;
      const YAML::Node wall = r.required(item, path, side);
      r.only_keys(wall, wpath, {"angle_deg", "mu"});
      VGrooveSpec::Wall& w = std::string_view(side) == "left_wall" ? g.left : g.right;
      w.angle_rad = r.number(r.required(wall, wpath, "angle_deg"), wpath + ".angle_deg", {0.0, 90.0, true, true}) *
                    kDegToRad;
      w.mu = mu(r, wall, wpath);
      if (walls.angle_deg > 0.0) w.angle_rad = walls.angle_deg * kDegToRad;
      if (walls.mu > 0.0) w.mu = walls.mu;
    }
    for (Surface& s : make_vgroove(g)) out.push_back(std::move(s));
  } else {
    r.fail(type_node, path + ".type", "value '" + value_text(type_node) + "' is not one of flat, incline, plane, vgroove");
  }
  for (std::size_t i = first; i < out.size(); ++i) origin.push_back(path);
}

Terrain build(const YAML::Node& root, std::string_view source, const WallOverrides& walls) {
  const Reader r{std::string(source)};
  if (!root.IsDefined() || root.IsNull()) r.fail(root, "", "the file is empty");
  r.only_keys(root, "", {"surfaces"});
  const YAML::Node list = r.required(root, "", "surfaces");
  if (!list.IsSequence() || list.size() == 0) {
    r.fail(list, "surfaces", "value '" + value_text(list) + "' is not a non-empty list");
  }
  std::vector<Surface> surfaces;
  std::vector<std::string> origin;
  for (std::size_t i = 0; i < list.size(); ++i) {
    try {
      append_surfaces(r, list[i], i, walls, surfaces, origin);
    } catch (const std::invalid_argument& e) {
      r.fail(list[i], Reader::item("surfaces", i), e.what());
    }
  }
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      if (surfaces[k].name == surfaces[i].name) {
        r.fail(list, origin[i] + ".name", "value '" + surfaces[i].name + "' is already the name of " + origin[k]);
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
  return build(config::parse_yaml(text, source_name), source_name, walls);
}

Terrain load_terrain_file(const std::string& path, const WallOverrides& walls) {
  return parse_terrain_yaml(config::read_text_file(path, "terrain file"), path, walls);
}

}  // namespace groove::terrain
