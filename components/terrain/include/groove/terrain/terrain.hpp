#pragma once
// Terrain: a set of planar surfaces, each one side of a solid, with its own friction coefficient,
// optionally bounded. Flat ground, inclines and the V-groove of the paper's experiment are all
// built from such surfaces (terrain_yaml.hpp loads them from files). The simulated plants stand on
// it (their contact forces are theirs: hal/sim/contact_model.hpp), the planner's known-terrain
// option reads its planes and normals, the tools load its files.
//
// Geometry of one surface S (frames: W = world, z up):
//   - the plane through p_WS with unit normal n_W; n_W points out of the solid into free space;
//   - a fixed tangent basis (t1_W, t2_W) with t1 × t2 = n: a plant's contact model keeps its
//     tangential (stick-anchor) state in these coordinates;
//   - bounds_W: an axis-aligned box in world coordinates; a contact exists only where the contact
//     point (the foot centre projected onto the plane) lies in the box. Unbounded by default.
//     Edges are not rounded: a sphere whose projection leaves the box loses that surface.
//
// A sphere of centre c and radius r penetrates S by δ = r − (c − p_WS)·n_W. A contact is reported
// for δ > 0 with the contact point on the plane, p_WP = c − (r − δ) n_W, i.e. the centre's
// projection. Overlapping unbounded surfaces behave like the union of their solids, so a convex
// composition (a ramp rising from flat ground, a V-groove) needs no bounds at all; bounds are what
// make concave or finite pieces (a groove of finite length, a raised patch). These sphere queries
// are geometry only (depth, normal, point, μ of each surface touched); the forces are the plant's.

#include <array>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace groove::terrain {

struct Surface {
  std::string name;
  Eigen::Vector3d p_WS{Eigen::Vector3d::Zero()};   // a point on the plane, m
  Eigen::Vector3d n_W{Eigen::Vector3d::UnitZ()};   // unit normal, out of the solid
  Eigen::Vector3d t1_W{Eigen::Vector3d::UnitX()};  // tangent basis, t1 × t2 = n
  Eigen::Vector3d t2_W{Eigen::Vector3d::UnitY()};
  double mu = 0.0;                                 // Coulomb friction coefficient, ≥ 0
  Eigen::AlignedBox3d bounds_W{unbounded()};       // where contact points may lie, m

  // A surface through `p_WS` with normal `n_W` (normalised here) and a tangent basis derived
  // from it: t1 is the world x axis projected onto the plane (or y if x is nearly normal).
  // Throws std::invalid_argument naming `name` for a zero/non-finite normal or a negative or
  // non-finite μ.
  static Surface plane(std::string name, const Eigen::Vector3d& p_WS, const Eigen::Vector3d& n_W,
                       double mu, const Eigen::AlignedBox3d& bounds_W = unbounded());
  static Eigen::AlignedBox3d unbounded();

  // Signed distance of `p_W` from the plane along n_W, m (> 0 on the free side).
  double signed_distance(const Eigen::Vector3d& p_W) const { return (p_W - p_WS).dot(n_W); }
};

// One sphere–surface contact.
struct SurfaceContact {
  int surface = -1;                            // index into Terrain::surfaces()
  double depth_m = 0.0;                        // penetration δ > 0
  Eigen::Vector3d n_W{Eigen::Vector3d::UnitZ()};  // contact normal (the surface's), into free space
  Eigen::Vector3d p_WP{Eigen::Vector3d::Zero()};  // contact point on the plane
  double mu = 0.0;
};

// Contacts of one sphere, deepest first. A foot in the V-groove's corner touches two surfaces;
// kMaxContacts leaves room for a corner of three.
struct SphereContacts {
  static constexpr int kMaxContacts = 3;
  std::array<SurfaceContact, kMaxContacts> contacts{};
  int count = 0;
};

// Builders for the terrain pieces of the project (the YAML loader uses them). Angles in rad.

// Horizontal ground at height z = height_m.
Surface make_flat(std::string name, double height_m, double mu,
                  const Eigen::AlignedBox3d& bounds_W = Surface::unbounded());

// A plane through p_WS rising at `angle_rad` from horizontal (0 ≤ angle < π/2) towards the
// horizontal direction at `uphill_azimuth_rad` (from +x towards +y): its normal is
// (−sin θ cos ψ, −sin θ sin ψ, cos θ).
Surface make_incline(std::string name, double angle_rad, double uphill_azimuth_rad,
                     const Eigen::Vector3d& p_WS, double mu,
                     const Eigen::AlignedBox3d& bounds_W = Surface::unbounded());

// A V-groove along +x: a flat bottom of width bottom_width_m centred on y = centre_y_m at height
// bottom_z_m, and two walls rising from its edges at their angles to wall_height_m above the
// bottom, all spanning x ∈ [start_x_m, start_x_m + length_m]. The left wall is on the +y side.
struct VGrooveSpec {
  struct Wall {
    double angle_rad = 0.0;  // from horizontal, (0, π/2)
    double mu = 0.0;
  };
  std::string name;
  double start_x_m = 0.0;
  double length_m = 0.0;       // > 0
  double centre_y_m = 0.0;
  double bottom_z_m = 0.0;
  double bottom_width_m = 0.0; // ≥ 0; 0 gives a sharp V with no bottom surface
  double bottom_mu = 0.0;
  double wall_height_m = 0.0;  // > 0
  Wall left;
  Wall right;
};
// Surfaces "<name>.bottom" (if the width is > 0), "<name>.left", "<name>.right". Throws
// std::invalid_argument naming the field for a value out of range.
std::vector<Surface> make_vgroove(const VGrooveSpec& spec);

class Terrain {
 public:
  Terrain() = default;
  // Throws std::invalid_argument if a surface is malformed (see Surface::plane) or two surfaces
  // share a name.
  explicit Terrain(std::vector<Surface> surfaces);

  std::span<const Surface> surfaces() const { return surfaces_; }
  int size() const { return static_cast<int>(surfaces_.size()); }
  const Surface& surface(int i) const { return surfaces_[static_cast<std::size_t>(i)]; }
  // Index of the surface called `name`, or -1.
  int find(std::string_view name) const;

  // Penetration of the sphere (centre c_W, radius r) into surface i: fills `contact` and returns
  // true if δ > 0 and the contact point lies within the surface's bounds. Allocation-free.
  bool contact(int i, const Eigen::Vector3d& c_W, double radius_m, SurfaceContact& contact) const;
  // All contacts of the sphere, deepest first, at most SphereContacts::kMaxContacts (the
  // deepest are kept). Allocation-free.
  void contacts(const Eigen::Vector3d& c_W, double radius_m, SphereContacts& out) const;
  // The vertical lift (world z, m; negative: a drop) that brings the sphere (centre c_W, radius)
  // into touch with the terrain from above: the largest over the surfaces it can land on (not
  // vertical, the contact point after the lift within bounds), so that it then penetrates none
  // of them. −inf if it lands on no surface. Allocation-free.
  double touchdown_lift_m(const Eigen::Vector3d& c_W, double radius_m) const;

 private:
  std::vector<Surface> surfaces_;
};

}  // namespace groove::terrain
