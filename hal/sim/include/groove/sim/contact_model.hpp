#pragma once
// Compliant contact between spheres (the robot's feet) and terrain surfaces, written as a smooth
// enough right-hand side for an ODE integrator: forces are functions of the kinematics and of a
// continuous tangential state, with no events and no state resets.
//
// Normal force (Hunt–Crossley). With penetration δ > 0 and its rate δ̇ = −n·v_P:
//     f_n = max(0, k δ^p (1 + α δ̇))            (equivalently k δ^p + c δ^p δ̇ with c = α k)
// f_n is zero at δ = 0 and C¹ there for p > 1, it never pulls (clamped at 0 while separating
// fast), and its dissipation vanishes with the penetration (no force jump on touchdown).
//
// Tangential force: an elasto-plastic stick–slip model with a real static phase (after Dupont,
// Hayward, Armstrong & Altpeter, "Single state elastoplastic friction models", IEEE TAC 2002,
// extended to two tangent dimensions). Per (sphere, surface) pair, a 2-vector z — the stretch of
// a tangential spring from the foot's stick anchor, in the surface's (t1, t2) basis — is part of
// the continuous state:
//     z_max = μ f_n / k_t                        stretch at which the spring reaches the cone
//     w     = |z| / z_max,  ẑ = z/|z|,  v_r = ẑ·v_t    (v_t: tangential velocity of the contact point)
//     ż     = g v_t − a(w) max(g v_r, 0) ẑ − max(0, |z| − z_max)/τ ẑ
//     f_t   = −k_t z − b_t ż,   then scaled back onto the cone if |f_t| > μ f_n
// with a(w) = 0 for w ≤ β, 1 for w ≥ 1 and ½(1 + sin(π(w − (1+β)/2)/(1−β))) in between (C¹),
// and g = smoothstep(f_n / f_e) the anchor's engagement: 1 as soon as the foot carries more than
// f_e (1 N by default, < 0.5 % of a standing HyQ foot's load), rising smoothly from 0 at
// touchdown. Without it ż would jump from 0 to v_t at the instant of touchdown of a foot that
// lands moving sideways, a discontinuity that CVODE's error test cannot pass at tight tolerances.
//   - Stick (w ≤ β, g = 1): ż = v_t, the anchor is fixed, the foot is held by a spring-damper. Under a
//     constant load inside β·μ f_n the foot comes to rest and stays: no creep, however long.
//   - Slip: once the spring reaches the cone, the part of v_t that would stretch it further moves
//     the anchor instead; |z| stays at z_max and f_t = −μ f_n ẑ, Coulomb sliding, with ẑ turning
//     into the slip direction.
//   - The relaxation term pulls an over-stretched spring (f_n dropped) back to the cone, and
//     releases it completely out of contact (z_max = 0), so a foot lands with a fresh anchor.
// The state is one 2-vector per (sphere, surface), so a foot touching two walls of the V-groove
// has an independent stick anchor on each.
//
// Defaults (ContactParameters) are tuned for HyQ, ≈ 85 kg on 4 feet of radius 0.02175 m, i.e.
// ≈ 208 N per foot: penetration (208/k)^(1/p) = 2.2 mm; on a 21 kg point mass the normal mode
// has damping ratio ≈ 0.3 at rest and the stick spring deflects 0.52 mm under 104 N (the
// tangential load of a foot on a 30° slope).

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "groove/terrain/terrain.hpp"

namespace groove::sim {

// The plant's contacts are against the terrain of components/terrain; its names, imported here.
using terrain::make_flat;
using terrain::make_incline;
using terrain::make_vgroove;
using terrain::SphereContacts;
using terrain::Surface;
using terrain::SurfaceContact;
using terrain::Terrain;
using terrain::VGrooveSpec;

struct ContactParameters {
  double stiffness = 2.0e6;                // k, N/m^p
  double exponent = 1.5;                   // p (1.5: Hertz sphere on plane), ≥ 1
  double dissipation_s_m = 5.0;            // α, s/m
  double tangential_stiffness_N_m = 2.0e5; // k_t
  double tangential_damping_N_s_m = 1.0e3; // b_t
  double stick_fraction = 0.9;             // β ∈ (0, 1): elastic while |k_t z| ≤ β μ f_n
  double engagement_force_N = 1.0;         // f_e > 0: the anchor is fully engaged above it
  double relaxation_time_s = 0.005;        // τ > 0

  // Throws std::invalid_argument naming the field and value.
  void validate() const;
};

enum class ContactPhase : std::uint8_t {
  kSeparated = 0,  // no force (no penetration, or separating fast enough that f_n clamps to 0)
  kStick,          // elastic: w ≤ β
  kSlip,           // the anchor slides: w > β
};

// One (sphere, surface) pair: force in the surface's frame and the anchor-state rate.
struct PairForce {
  double f_n_N = 0.0;                          // normal force, ≥ 0
  Eigen::Vector2d f_t_N{Eigen::Vector2d::Zero()};  // tangential force in (t1, t2)
  Eigen::Vector2d z_dot_m_s{Eigen::Vector2d::Zero()};
  ContactPhase phase = ContactPhase::kSeparated;
};

// The pair law above. depth_m ≤ 0 means no contact (force zero, z relaxes to 0). v_t_m_s is the
// tangential velocity of the contact point in (t1, t2), z_m the anchor stretch. Allocation-free.
PairForce evaluate_pair(const ContactParameters& params, double mu, double depth_m,
                        double depth_rate_m_s, const Eigen::Vector2d& v_t_m_s,
                        const Eigen::Vector2d& z_m);

// Motion of the body carrying one contact sphere.
struct SphereMotion {
  Eigen::Vector3d p_WC{Eigen::Vector3d::Zero()};  // sphere centre, m
  Eigen::Vector3d v_WC{Eigen::Vector3d::Zero()};  // velocity of the centre, m/s
  Eigen::Vector3d w_W{Eigen::Vector3d::Zero()};   // angular velocity of the body, rad/s
};

// Result per (sphere, surface) pair, for ground truth and tests.
struct PairResult {
  PairForce force;
  double depth_m = 0.0;                         // δ > 0 in contact, 0 otherwise
  Eigen::Vector3d f_W{Eigen::Vector3d::Zero()};     // force on the sphere, world
  Eigen::Vector3d p_WP{Eigen::Vector3d::Zero()};    // contact point on the plane
  Eigen::Vector3d v_slip_W{Eigen::Vector3d::Zero()};  // tangential velocity of the contact point
};

// Sum over the surfaces for one sphere.
struct SphereResult {
  Eigen::Vector3d f_W{Eigen::Vector3d::Zero()};   // total contact force on the sphere, N
  Eigen::Vector3d m_W{Eigen::Vector3d::Zero()};   // its moment about the sphere centre, N m
  bool in_contact = false;                          // some pair has f_n > 0
  Eigen::Vector3d v_slip_W{Eigen::Vector3d::Zero()};  // slip velocity of the most loaded pair
  Eigen::Vector3d n_W{Eigen::Vector3d::Zero()};       // that pair's surface normal (0 out of contact)
  double mu = 0.0;                                    // and its friction coefficient
};

// The contact model of a set of spheres against one terrain. Immutable after construction; the
// per-call results go into a ContactResults made by make_results().
//
// Continuous state: 2 × num_spheres × num_surfaces values, the anchor stretch z of each pair,
// pair (sphere i, surface s) at offset 2 (i · num_surfaces + s), in the surface's (t1, t2) basis.
class TerrainContactModel {
 public:
  struct Results {
    std::vector<PairResult> pairs;    // index i · num_surfaces + s
    std::vector<SphereResult> spheres;
  };

  // Throws std::invalid_argument for invalid parameters or a non-positive radius.
  TerrainContactModel(terrain::Terrain terrain, const ContactParameters& params,
                      std::vector<double> sphere_radii_m);

  int num_spheres() const { return static_cast<int>(radii_m_.size()); }
  int num_surfaces() const { return terrain_.size(); }
  int state_size() const { return 2 * num_spheres() * num_surfaces(); }
  const terrain::Terrain& terrain() const { return terrain_; }
  const ContactParameters& parameters() const { return params_; }
  double radius(int sphere) const { return radii_m_[static_cast<std::size_t>(sphere)]; }

  Results make_results() const;

  // Contact forces for the spheres' motion and anchor state z (state_size()), writing the
  // anchor-state rates to z_dot (state_size()) and the forces to `results`. Allocation-free.
  void evaluate(std::span<const SphereMotion> spheres, std::span<const double> z,
                std::span<double> z_dot, Results& results) const;

 private:
  terrain::Terrain terrain_;
  ContactParameters params_;
  std::vector<double> radii_m_;
};

}  // namespace groove::sim
