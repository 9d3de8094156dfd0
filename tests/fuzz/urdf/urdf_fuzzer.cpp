// Fuzzes the URDF loader (model::parse_urdf: tinyxml2 structure check, urdfdom, model builder).
// A malformed robot must be rejected with std::runtime_error; a robot that loads must be usable:
// forward kinematics and RNEA at the neutral configuration run on it. Anything else escaping (or
// any sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "groove/model/configuration.hpp"
#include "groove/model/data.hpp"
#include "groove/model/kinematics.hpp"
#include "groove/model/rnea.hpp"
#include "groove/model/urdf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  groove::model::UrdfOptions options;
  options.fixed_base = size % 2 == 1;  // both base kinds, decided by the input
  try {
    const groove::model::Model model = groove::model::parse_urdf(xml, "<fuzz>", options);
    groove::model::Data workspace(model);
    const Eigen::VectorXd q = groove::model::neutral(model);
    const Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv());
    groove::model::forward_kinematics(model, workspace, q);
    (void)groove::model::rnea(model, workspace, q, v, v);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
