// groove::model on HyQ (hal/hyq/hyq.urdf) with random states: the algorithms the simulator and the
// controller call every tick. Each iteration takes the next state of a pool, so no two
// consecutive calls see the same input. Targets on the project's 2-core machine class (medians):
// RNEA <= 1.5 us, CRBA <= 0.8 us, ABA <= 3.5 us, all joint Jacobians <= 0.6 us.

#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "groove/model/aba.hpp"
#include "groove/model/centroidal.hpp"
#include "groove/model/crba.hpp"
#include "groove/model/data.hpp"
#include "groove/model/feet.hpp"
#include "groove/model/joint_map.hpp"
#include "groove/model/kinematics.hpp"
#include "groove/model/rnea.hpp"
#include "groove/model/urdf.hpp"

namespace {

using namespace groove::model;

struct Fixture {
  Fixture()
      : model(load_urdf(std::string(GROOVE_SOURCE_DIR) + "/hal/hyq/hyq.urdf")),
        map(model, load_joint_map(std::string(GROOVE_SOURCE_DIR) + "/hal/hyq/hyq_joint_map.yaml")),
        data(model) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (int s = 0; s < kStates; ++s) {
      Eigen::VectorXd q(model.nq());
      Eigen::Quaterniond quat(uniform(rng), uniform(rng), uniform(rng), uniform(rng));
      quat.normalize();
      q.head<3>() << uniform(rng), uniform(rng), 0.6 + 0.1 * uniform(rng);
      q.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
      for (const Joint& joint : model.joints()) {
        q[joint.idx_q] = 0.5 * (joint.lower + joint.upper) + 0.5 * (joint.upper - joint.lower) * uniform(rng);
      }
      qs.push_back(q);
      vs.push_back(Eigen::VectorXd::Random(model.nv()) * 2.0);
      as.push_back(Eigen::VectorXd::Random(model.nv()) * 5.0);
      taus.push_back(Eigen::VectorXd::Random(model.nv()) * 50.0);
    }
  }

  static constexpr int kStates = 256;
  Model model;
  JointMap map;
  Data data;
  std::vector<Eigen::VectorXd> qs, vs, as, taus;
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_Rnea(benchmark::State& state) {
  Fixture& f = fixture();
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rnea(f.model, f.data, f.qs[k], f.vs[k], f.as[k]).data());
    k = (k + 1) % Fixture::kStates;
  }
}
BENCHMARK(BM_Rnea);

void BM_GeneralizedGravity(benchmark::State& state) {
  Fixture& f = fixture();
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(generalized_gravity(f.model, f.data, f.qs[k]).data());
    k = (k + 1) % Fixture::kStates;
  }
}
BENCHMARK(BM_GeneralizedGravity);

void BM_Crba(benchmark::State& state) {
  Fixture& f = fixture();
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(crba(f.model, f.data, f.qs[k]).data());
    k = (k + 1) % Fixture::kStates;
  }
}
BENCHMARK(BM_Crba);

void BM_Aba(benchmark::State& state) {
  Fixture& f = fixture();
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(aba(f.model, f.data, f.qs[k], f.vs[k], f.taus[k]).data());
    k = (k + 1) % Fixture::kStates;
  }
}
BENCHMARK(BM_Aba);

void BM_ForwardKinematics(benchmark::State& state) {
  Fixture& f = fixture();
  int k = 0;
  for (auto _ : state) {
    forward_kinematics(f.model, f.data, f.qs[k]);
    benchmark::DoNotOptimize(f.data.X_WB.back().p.data());
    k = (k + 1) % Fixture::kStates;
  }
}
BENCHMARK(BM_ForwardKinematics);

// Forward kinematics and every joint's world-frame Jacobian column (Pinocchio's
// computeJointJacobians).
void BM_AllJointJacobians(benchmark::State& state) {
  Fixture& f = fixture();
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(compute_joint_jacobians(f.model, f.data, f.qs[k]).data());
    k = (k + 1) % Fixture::kStates;
  }
}
BENCHMARK(BM_AllJointJacobians);

// Forward kinematics and the four 3×nv world-aligned foot Jacobians.
void BM_FourFootJacobians(benchmark::State& state) {
  Fixture& f = fixture();
  Eigen::Matrix<double, 12, Eigen::Dynamic> J(12, f.model.nv());
  int k = 0;
  for (auto _ : state) {
    forward_kinematics(f.model, f.data, f.qs[k]);
    for (groove::Leg leg : groove::kLegs) foot_jacobian(f.model, f.data, f.map, leg, J.middleRows<3>(3 * index(leg)));
    benchmark::DoNotOptimize(J.data());
    k = (k + 1) % Fixture::kStates;
  }
}
BENCHMARK(BM_FourFootJacobians);

// Whole-robot CoM and its 3×nv Jacobian.
void BM_ComAndJacobian(benchmark::State& state) {
  Fixture& f = fixture();
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(com_jacobian(f.model, f.data, f.qs[k]).data());
    benchmark::DoNotOptimize(f.data.p_WCom.data());
    k = (k + 1) % Fixture::kStates;
  }
}
BENCHMARK(BM_ComAndJacobian);

void BM_CentroidalMomentumMatrix(benchmark::State& state) {
  Fixture& f = fixture();
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(centroidal_momentum_matrix(f.model, f.data, f.qs[k]).data());
    k = (k + 1) % Fixture::kStates;
  }
}
BENCHMARK(BM_CentroidalMomentumMatrix);

}  // namespace

BENCHMARK_MAIN();
