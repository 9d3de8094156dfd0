#pragma once
// Shared pieces of the model tests: file paths, random states, and MuJoCo as the independent
// oracle (test-only dependency). MuJoCo reads the same URDF text without its <visual> and
// <collision> elements (meshes are not needed for dynamics and may be absent), with a <mujoco>
// block so that it keeps links attached by fixed joints as separate bodies (their frames stay
// observable) and takes inertias only from <inertial>.
//
// One refinement: MuJoCo's compiler diagonalizes each inertia with a Jacobi iteration that stops
// at rotations below ~1e-6 rad (mju_eig3), which leaves HyQ's trunk Ixy at 0.0283748416 for
// 0.028375 — a 1e-7 kg m^2 error, above the 1e-9 the tests ask — and it rejects placeholder
// inertias that only become valid once merged (balanceinertia alters them). The oracle therefore
// replaces MuJoCo's principal moments and axes with an exact decomposition (Eigen) of each
// <inertial> read from the URDF text here with tinyxml2, independently of groove's parser.

#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/Eigenvalues>
#include <mujoco/mujoco.h>
#include <tinyxml2.h>

#include "groove/model/model.hpp"

namespace groove::model::testing {

inline std::string source_path(const std::string& relative) {
  return std::string(GROOVE_SOURCE_DIR) + "/" + relative;
}
inline std::string hyq_urdf() { return source_path("hal/hyq/hyq.urdf"); }
inline std::string hyq_joint_map() { return source_path("hal/hyq/hyq_joint_map.yaml"); }
inline std::string test_urdf(const std::string& name) {
  return source_path("tests/unit/model/data/" + name);
}

inline std::string read_file(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read " + path);
  std::ostringstream content;
  content << file.rdbuf();
  return content.str();
}

struct State {
  Eigen::VectorXd q;
  Eigen::VectorXd v;
  Eigen::VectorXd a;
};

// A random state: base anywhere near the origin with any orientation, joints in [-1.5, 1.5] rad
// (or m), rates and accelerations in [-2, 2].
inline State random_state(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  State s;
  s.q = Eigen::VectorXd::Zero(model.nq());
  s.v = Eigen::VectorXd::Zero(model.nv());
  s.a = Eigen::VectorXd::Zero(model.nv());
  const int q0 = model.joint_q_offset();
  if (model.floating_base()) {
    for (int k = 0; k < 3; ++k) s.q[k] = uniform(rng);
    Eigen::Quaterniond quat(uniform(rng), uniform(rng), uniform(rng), uniform(rng));
    quat.normalize();
    s.q.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
  }
  for (int k = 0; k < model.num_joints(); ++k) s.q[q0 + k] = 1.5 * uniform(rng);
  for (int k = 0; k < model.nv(); ++k) {
    s.v[k] = 2.0 * uniform(rng);
    s.a[k] = 2.0 * uniform(rng);
  }
  return s;
}

// A URDF loaded by MuJoCo, addressed by names only (no groove code involved).
class MujocoRobot {
 public:
  explicit MujocoRobot(const std::string& urdf_path) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(read_file(urdf_path).c_str()) != tinyxml2::XML_SUCCESS) {
      throw std::runtime_error("tinyxml2 cannot parse " + urdf_path);
    }
    tinyxml2::XMLElement* robot = doc.RootElement();
    for (tinyxml2::XMLElement* link = robot->FirstChildElement("link"); link != nullptr;
         link = link->NextSiblingElement("link")) {
      for (const char* tag : {"visual", "collision"}) {
        while (tinyxml2::XMLElement* e = link->FirstChildElement(tag)) link->DeleteChild(e);
      }
    }
    tinyxml2::XMLElement* mujoco = doc.NewElement("mujoco");
    tinyxml2::XMLElement* compiler = mujoco->InsertNewChildElement("compiler");
    compiler->SetAttribute("discardvisual", "true");
    compiler->SetAttribute("fusestatic", "false");
    compiler->SetAttribute("inertiafromgeom", "false");
    compiler->SetAttribute("balanceinertia", "true");
    robot->InsertFirstChild(mujoco);
    tinyxml2::XMLPrinter printer;
    doc.Print(&printer);
    const std::string xml = printer.CStr();

    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    mj_makeEmptyFileVFS(vfs.get(), "robot.urdf", static_cast<int>(xml.size()));
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "robot.urdf")], xml.data(), xml.size());
    char error[1000] = "";
    m = mj_loadXML("robot.urdf", vfs.get(), error, sizeof(error));
    mj_deleteVFS(vfs.get());
    if (m == nullptr) throw std::runtime_error(std::string("MuJoCo: ") + error);
    refine_inertias(doc);
    d = mj_makeData(m);
  }
  ~MujocoRobot() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  MujocoRobot(const MujocoRobot&) = delete;
  MujocoRobot& operator=(const MujocoRobot&) = delete;

  int joint(const std::string& name) const {
    const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (id < 0) throw std::runtime_error("MuJoCo has no joint " + name);
    return id;
  }
  int body(const std::string& name) const {
    const int id = mj_name2id(m, mjOBJ_BODY, name.c_str());
    if (id < 0) throw std::runtime_error("MuJoCo has no body " + name);
    return id;
  }
  // Index of the free joint, or -1.
  int free_joint() const {
    for (int j = 0; j < m->njnt; ++j) {
      if (m->jnt_type[j] == mjJNT_FREE) return j;
    }
    return -1;
  }
  Eigen::Vector3d body_position(const std::string& name) const {
    return Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body(name));
  }
  Eigen::Matrix3d body_rotation(const std::string& name) const {
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * body(name));
  }
  Eigen::Vector3d com() const { return Eigen::Map<const Eigen::Vector3d>(d->subtree_com); }
  // The full nv×nv inertia matrix after mj_forward, in MuJoCo's dof order.
  Eigen::MatrixXd mass_matrix() const {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(m->nv, m->nv);
    mj_fullM(m, M.data(), d->qM);
    return M;
  }

  mjModel* m = nullptr;
  mjData* d = nullptr;

 private:
  static Eigen::Vector3d read_vector(const tinyxml2::XMLElement* e, const char* attribute) {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    const char* text = e != nullptr ? e->Attribute(attribute) : nullptr;
    if (text != nullptr) {
      std::istringstream in(text);
      in >> x.x() >> x.y() >> x.z();
    }
    return x;
  }

  void refine_inertias(const tinyxml2::XMLDocument& doc) {
    for (const tinyxml2::XMLElement* link = doc.RootElement()->FirstChildElement("link"); link != nullptr;
         link = link->NextSiblingElement("link")) {
      const tinyxml2::XMLElement* inertial = link->FirstChildElement("inertial");
      if (inertial == nullptr) continue;
      const int b = mj_name2id(m, mjOBJ_BODY, link->Attribute("name"));
      if (b <= 0) continue;  // a `world` root's inertial is not part of the robot
      const tinyxml2::XMLElement* in = inertial->FirstChildElement("inertia");
      Eigen::Matrix3d I;
      I << in->DoubleAttribute("ixx"), in->DoubleAttribute("ixy"), in->DoubleAttribute("ixz"),
          in->DoubleAttribute("ixy"), in->DoubleAttribute("iyy"), in->DoubleAttribute("iyz"),
          in->DoubleAttribute("ixz"), in->DoubleAttribute("iyz"), in->DoubleAttribute("izz");
      const Eigen::Vector3d rpy = read_vector(inertial->FirstChildElement("origin"), "rpy");
      const Eigen::Matrix3d R = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(R * I * R.transpose());
      Eigen::Matrix3d axes = eigen.eigenvectors();
      if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
      const Eigen::Quaterniond quat(axes);
      for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] = eigen.eigenvalues()[k];
      m->body_iquat[4 * b] = quat.w();
      m->body_iquat[4 * b + 1] = quat.x();
      m->body_iquat[4 * b + 2] = quat.y();
      m->body_iquat[4 * b + 3] = quat.z();
    }
  }
};

// MuJoCo as the oracle for a groove Model of the same file, with conversions between the two
// state conventions. MuJoCo's free joint: qvel = [v_W (world), ω_B (body)]; groove's:
// v = [v_B, ω_B], both body axes.
class MujocoOracle {
 public:
  MujocoOracle(const std::string& urdf_path, const Model& model) : model_(model), robot_(urdf_path) {
    m_ = robot_.m;
    d_ = robot_.d;
    for (const Joint& joint : model.joints()) {
      const int id = robot_.joint(joint.name);
      joint_qpos_.push_back(m_->jnt_qposadr[id]);
      joint_dof_.push_back(m_->jnt_dofadr[id]);
    }
    const int free = robot_.free_joint();
    if (free >= 0) {
      free_qpos_ = m_->jnt_qposadr[free];
      free_dof_ = m_->jnt_dofadr[free];
    }
    if (model.floating_base() != (free_dof_ >= 0)) throw std::runtime_error("base types differ");
    if (m_->nv != model.nv()) throw std::runtime_error("MuJoCo nv differs");
  }

  double total_mass() const { return mj_getTotalmass(m_); }

  // Sets MuJoCo's state from groove's (q, v) and runs its forward pass (kinematics, CoM, inertia).
  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    mj_resetData(m_, d_);
    const int q0 = model_.joint_q_offset();
    for (int k = 0; k < model_.num_joints(); ++k) {
      d_->qpos[joint_qpos_[k]] = q[q0 + k];
      d_->qvel[joint_dof_[k]] = v[model_.joints()[k].idx_v];
    }
    if (model_.floating_base()) {
      for (int k = 0; k < 7; ++k) d_->qpos[free_qpos_ + k] = q[k];
      const Eigen::Vector3d v_W = base_rotation(q) * v.head<3>();
      for (int k = 0; k < 3; ++k) {
        d_->qvel[free_dof_ + k] = v_W[k];
        d_->qvel[free_dof_ + 3 + k] = v[3 + k];
      }
    }
    q_ = q;
    v_ = v;
    mj_forward(m_, d_);
  }

  // Joint-space inertia matrix in groove's coordinates.
  Eigen::MatrixXd mass_matrix() const {
    const Eigen::MatrixXd T = velocity_map();
    return T.transpose() * robot_.mass_matrix() * T;
  }

  // tau = M a + C v + g (no passive forces) in groove's coordinates.
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& a) {
    Eigen::VectorXd qacc = Eigen::VectorXd::Zero(m_->nv);
    scatter(a, qacc);
    if (model_.floating_base()) {
      // d/dt (R v_B) = R (a_B + ω_B × v_B).
      const Eigen::Vector3d a_W = base_rotation(q_) * (a.head<3>() + v_.segment<3>(3).cross(v_.head<3>()));
      qacc.segment(free_dof_, 3) = a_W;
    }
    for (int k = 0; k < m_->nv; ++k) d_->qacc[k] = qacc[k];
    Eigen::VectorXd result(m_->nv);
    mj_rne(m_, d_, 1, result.data());
    return velocity_map().transpose() * result;
  }

  Eigen::Vector3d com() const { return robot_.com(); }
  Eigen::Vector3d body_position(const std::string& name) const { return robot_.body_position(name); }
  Eigen::Matrix3d body_rotation(const std::string& name) const { return robot_.body_rotation(name); }

 private:
  static Eigen::Matrix3d base_rotation(const Eigen::VectorXd& q) {
    return Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  }
  // groove v-vector -> MuJoCo dof order (no frame change).
  void scatter(const Eigen::VectorXd& x, Eigen::VectorXd& x_mj) const {
    for (int k = 0; k < model_.num_joints(); ++k) x_mj[joint_dof_[k]] = x[model_.joints()[k].idx_v];
    if (model_.floating_base()) x_mj.segment(free_dof_, 6) = x.head<6>();
  }
  // T with qvel_mj = T v: the dof permutation and, for a free joint, v_W = R v_B.
  Eigen::MatrixXd velocity_map() const {
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(m_->nv, model_.nv());
    for (int k = 0; k < model_.num_joints(); ++k) T(joint_dof_[k], model_.joints()[k].idx_v) = 1.0;
    if (model_.floating_base()) {
      T.block<3, 3>(free_dof_, 0) = base_rotation(q_);
      T.block<3, 3>(free_dof_ + 3, 3).setIdentity();
    }
    return T;
  }

  const Model& model_;
  MujocoRobot robot_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::vector<int> joint_qpos_;
  std::vector<int> joint_dof_;
  int free_qpos_ = -1;
  int free_dof_ = -1;
  Eigen::VectorXd q_;
  Eigen::VectorXd v_;
};

// Largest entry of |a - b| relative to max(1, largest entry of |b|).
inline double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace groove::model::testing
