#include "groove/terrain/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace groove::terrain {

Eigen::AlignedBox3d Surface::unbounded() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  return Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-inf), Eigen::Vector3d::Constant(inf));
}

Surface Surface::plane(std::string name, const Eigen::Vector3d& p_WS, const Eigen::Vector3d& n_W,
                       double mu, const Eigen::AlignedBox3d& bounds_W) {
  const auto fail = [&name](const std::string& what) {
    throw std::invalid_argument("terrain surface '" + name + "': " + what);
  };
  if (!p_WS.allFinite()) fail("point is not finite");
  const double norm = n_W.norm();
  if (!std::isfinite(norm) || norm < 1e-9) fail("normal must be a finite non-zero vector");
  if (!(mu >= 0.0) || !std::isfinite(mu)) {
    std::ostringstream msg;
    msg << "mu = " << mu << " must be finite and >= 0";
    fail(msg.str());
  }
  if ((bounds_W.min().array() > bounds_W.max().array()).any()) fail("bounds have min > max");

  Surface s;
  s.name = std::move(name);
  s.p_WS = p_WS;
  s.n_W = n_W / norm;
  // The world x axis projected onto the plane keeps t1 "forward" on flat ground and inclines.
  const Eigen::Vector3d axis =
      std::abs(s.n_W.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  s.t1_W = (axis - axis.dot(s.n_W) * s.n_W).normalized();
  s.t2_W = s.n_W.cross(s.t1_W);
  s.mu = mu;
  s.bounds_W = bounds_W;
  return s;
}

Terrain::Terrain(std::vector<Surface> surfaces) : surfaces_(std::move(surfaces)) {
  for (std::size_t i = 0; i < surfaces_.size(); ++i) {
    const Surface& s = surfaces_[i];
    if (std::abs(s.n_W.norm() - 1.0) > 1e-9 || std::abs(s.n_W.dot(s.t1_W)) > 1e-9 ||
        std::abs(s.t1_W.cross(s.t2_W).dot(s.n_W) - 1.0) > 1e-9) {
      throw std::invalid_argument("terrain surface '" + s.name +
                                  "': normal and tangent basis are not orthonormal "
                                  "(build surfaces with Surface::plane)");
    }
    for (std::size_t k = 0; k < i; ++k) {
      if (surfaces_[k].name == s.name) {
        throw std::invalid_argument("terrain: two surfaces are named '" + s.name + "'");
      }
    }
  }
}

int Terrain::find(std::string_view name) const {
  for (int i = 0; i < size(); ++i) {
    if (surface(i).name == name) return i;
  }
  return -1;
}

bool Terrain::contact(int i, const Eigen::Vector3d& c_W, double radius_m,
                      SurfaceContact& contact) const {
  const Surface& s = surface(i);
  const double distance = s.signed_distance(c_W);
  const double depth = radius_m - distance;
  if (!(depth > 0.0)) return false;
  const Eigen::Vector3d p_WP = c_W - distance * s.n_W;
  if (!s.bounds_W.contains(p_WP)) return false;
  contact.surface = i;
  contact.depth_m = depth;
  contact.n_W = s.n_W;
  contact.p_WP = p_WP;
  contact.mu = s.mu;
  return true;
}

void Terrain::contacts(const Eigen::Vector3d& c_W, double radius_m, SphereContacts& out) const {
  out.count = 0;
  SurfaceContact candidate;
  for (int i = 0; i < size(); ++i) {
    if (!contact(i, c_W, radius_m, candidate)) continue;
    // Insertion into the deepest-first list; the shallowest falls off when it is full.
    int pos = std::min(out.count, SphereContacts::kMaxContacts - 1);
    if (out.count == SphereContacts::kMaxContacts &&
        candidate.depth_m <= out.contacts[static_cast<std::size_t>(pos)].depth_m) {
      continue;
    }
    while (pos > 0 && out.contacts[static_cast<std::size_t>(pos - 1)].depth_m < candidate.depth_m) {
      out.contacts[static_cast<std::size_t>(pos)] = out.contacts[static_cast<std::size_t>(pos - 1)];
      --pos;
    }
    out.contacts[static_cast<std::size_t>(pos)] = candidate;
    out.count = std::min(out.count + 1, SphereContacts::kMaxContacts);
  }
}

double Terrain::touchdown_lift_m(const Eigen::Vector3d& c_W, double radius_m) const {
  double lift = -std::numeric_limits<double>::infinity();
  for (const Surface& surface : surfaces_) {
    // A vertical shift cannot bring a sphere onto a vertical surface.
    if (surface.n_W.z() < 1e-9) continue;
    const double needed = (radius_m - surface.signed_distance(c_W)) / surface.n_W.z();
    const Eigen::Vector3d c_lifted = c_W + Eigen::Vector3d(0.0, 0.0, needed);
    if (!surface.bounds_W.contains(c_lifted - radius_m * surface.n_W)) continue;
    lift = std::max(lift, needed);
  }
  return lift;
}

Surface make_flat(std::string name, double height_m, double mu, const Eigen::AlignedBox3d& bounds_W) {
  return Surface::plane(std::move(name), Eigen::Vector3d(0.0, 0.0, height_m),
                        Eigen::Vector3d::UnitZ(), mu, bounds_W);
}

Surface make_incline(std::string name, double angle_rad, double uphill_azimuth_rad,
                     const Eigen::Vector3d& p_WS, double mu, const Eigen::AlignedBox3d& bounds_W) {
  if (!(angle_rad >= 0.0 && angle_rad < std::numbers::pi / 2)) {
    throw std::invalid_argument("terrain surface '" + name + "': incline angle " +
                                std::to_string(angle_rad) + " rad must be in [0, pi/2)");
  }
  const double s = std::sin(angle_rad);
  const Eigen::Vector3d n_W(-s * std::cos(uphill_azimuth_rad), -s * std::sin(uphill_azimuth_rad),
                            std::cos(angle_rad));
  return Surface::plane(std::move(name), p_WS, n_W, mu, bounds_W);
}

std::vector<Surface> make_vgroove(const VGrooveSpec& g) {
  const auto require = [&g](bool ok, const char* field, double value, const char* what) {
    if (!ok) {
      std::ostringstream msg;
      msg << "V-groove '" << g.name << "': " << field << " = " << value << " " << what;
      throw std::invalid_argument(msg.str());
    }
  };
  require(std::isfinite(g.start_x_m), "start_x_m", g.start_x_m, "must be finite");
  require(g.length_m > 0.0 && std::isfinite(g.length_m), "length_m", g.length_m, "must be > 0");
  require(std::isfinite(g.centre_y_m), "centre_y_m", g.centre_y_m, "must be finite");
  require(std::isfinite(g.bottom_z_m), "bottom_z_m", g.bottom_z_m, "must be finite");
  require(g.bottom_width_m >= 0.0 && std::isfinite(g.bottom_width_m), "bottom_width_m",
          g.bottom_width_m, "must be >= 0");
  require(g.wall_height_m > 0.0 && std::isfinite(g.wall_height_m), "wall_height_m",
          g.wall_height_m, "must be > 0");
  require(g.left.angle_rad > 0.0 && g.left.angle_rad < std::numbers::pi / 2, "left.angle_rad", g.left.angle_rad,
          "must be in (0, pi/2)");
  require(g.right.angle_rad > 0.0 && g.right.angle_rad < std::numbers::pi / 2, "right.angle_rad",
          g.right.angle_rad, "must be in (0, pi/2)");

  constexpr double inf = std::numeric_limits<double>::infinity();
  const double x0 = g.start_x_m;
  const double x1 = g.start_x_m + g.length_m;
  const double z0 = g.bottom_z_m;
  const double z1 = g.bottom_z_m + g.wall_height_m;
  const double y_left_edge = g.centre_y_m + 0.5 * g.bottom_width_m;
  const double y_right_edge = g.centre_y_m - 0.5 * g.bottom_width_m;
  const double left_run = g.wall_height_m / std::tan(g.left.angle_rad);
  const double right_run = g.wall_height_m / std::tan(g.right.angle_rad);

  std::vector<Surface> surfaces;
  if (g.bottom_width_m > 0.0) {
    surfaces.push_back(make_flat(g.name + ".bottom", z0, g.bottom_mu,
                                 Eigen::AlignedBox3d(Eigen::Vector3d(x0, y_right_edge, -inf),
                                                     Eigen::Vector3d(x1, y_left_edge, inf))));
  }
  const double sl = std::sin(g.left.angle_rad);
  const double cl = std::cos(g.left.angle_rad);
  surfaces.push_back(Surface::plane(
      g.name + ".left", Eigen::Vector3d(x0, y_left_edge, z0), Eigen::Vector3d(0.0, -sl, cl),
      g.left.mu,
      Eigen::AlignedBox3d(Eigen::Vector3d(x0, y_left_edge, z0),
                          Eigen::Vector3d(x1, y_left_edge + left_run, z1))));
  const double sr = std::sin(g.right.angle_rad);
  const double cr = std::cos(g.right.angle_rad);
  surfaces.push_back(Surface::plane(
      g.name + ".right", Eigen::Vector3d(x0, y_right_edge, z0), Eigen::Vector3d(0.0, sr, cr),
      g.right.mu,
      Eigen::AlignedBox3d(Eigen::Vector3d(x0, y_right_edge - right_run, z0),
                          Eigen::Vector3d(x1, y_right_edge, z1))));
  return surfaces;
}

}  // namespace groove::terrain
