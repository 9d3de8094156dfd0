#include "groove/model/model.hpp"

#include <stdexcept>
#include <string>

namespace groove::model {
namespace {

template <typename Items>
int find_by_name(const Items& items, std::string_view name) {
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (items[k].name == name) return static_cast<int>(k);
  }
  return -1;
}

template <typename Items>
int require_by_name(const Items& items, std::string_view name, const char* kind,
                    const std::string& model_name) {
  const int id = find_by_name(items, name);
  if (id < 0) {
    throw std::invalid_argument("model '" + model_name + "' has no " + kind + " '" +
                                std::string(name) + "'");
  }
  return id;
}

}  // namespace

int Model::joint_id(std::string_view name) const {
  return require_by_name(joints_, name, "joint", name_);
}
int Model::frame_id(std::string_view name) const {
  return require_by_name(frames_, name, "frame", name_);
}
int Model::body_id(std::string_view name) const {
  return require_by_name(bodies_, name, "body", name_);
}
bool Model::has_joint(std::string_view name) const { return find_by_name(joints_, name) >= 0; }
bool Model::has_frame(std::string_view name) const { return find_by_name(frames_, name) >= 0; }

}  // namespace groove::model
