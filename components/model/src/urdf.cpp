#include "groove/model/urdf.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <unordered_set>
#include <vector>

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>

#include "model_builder.hpp"

namespace groove::model {
namespace {

using detail::JointSpec;
using detail::JointSpecType;
using detail::LinkSpec;
using detail::TreeSpec;

std::string quoted(const std::string& name) { return "'" + name + "'"; }

class UrdfError {
 public:
  explicit UrdfError(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void operator()(const std::string& element, const std::string& problem) const {
    throw std::runtime_error(source_ + ": " + element + ": " + problem);
  }

 private:
  std::string source_;
};

std::string element_at(std::string_view name, int line) {
  std::ostringstream out;
  out << '<' << name << "> at line " << line;
  return out.str();
}
std::string element_at(const tinyxml2::XMLElement& e) { return element_at(e.Name(), e.GetLineNum()); }

// "<element> at line N" and a plain description of a tinyxml2 parse error.
std::pair<std::string, std::string> describe_xml_error(const tinyxml2::XMLDocument& doc) {
  std::string where = "XML line " + std::to_string(doc.ErrorLineNum());
  const std::string_view detail = doc.ErrorStr();
  const auto name = detail.find("name=");
  if (name != std::string_view::npos) where = element_at(detail.substr(name + 5), doc.ErrorLineNum());
  std::string problem;
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT: problem = "not closed by its end tag"; break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE: problem = "malformed attribute"; break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT: problem = "malformed element"; break;
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: problem = "empty document"; break;
    default: problem = doc.ErrorName(); break;
  }
  return {where, "malformed XML: " + problem};
}

// What the structural check of the XML leaves for the rest of the loader.
struct XmlTree {
  std::vector<std::string> links;   // file order
  std::vector<std::string> joints;  // file order
  std::string root;
};

const std::unordered_set<std::string> kSupportedJointTypes{"revolute", "continuous", "prismatic",
                                                          "fixed", "floating"};

// Checks the document before urdfdom sees it: urdfdom loses the file order, accepts a link with
// two parents silently and reports other problems without naming the element.
XmlTree check_xml(const std::string& xml, const UrdfError& fail) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    const auto [where, problem] = describe_xml_error(doc);
    fail(where, problem);
  }
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (robot == nullptr) fail("document", "no root element");
  if (std::string_view(robot->Name()) != "robot") fail(element_at(*robot), "the root element is not <robot>");
  if (robot->Attribute("name") == nullptr) fail(element_at(*robot), "no 'name' attribute");

  XmlTree tree;
  std::unordered_map<std::string, int> link_line;
  for (const tinyxml2::XMLElement* e = robot->FirstChildElement("link"); e != nullptr;
       e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (name == nullptr || *name == '\0') fail(element_at(*e), "no 'name' attribute");
    if (!link_line.emplace(name, e->GetLineNum()).second) {
      fail("link " + quoted(name), "defined twice (lines " + std::to_string(link_line[name]) +
                                       " and " + std::to_string(e->GetLineNum()) + ")");
    }
    tree.links.emplace_back(name);
  }
  if (tree.links.empty()) fail(element_at(*robot), "no <link> element");

  std::unordered_map<std::string, std::string> parent_joint_of;  // child link -> joint
  std::unordered_map<std::string, std::vector<std::string>> children_of;
  std::unordered_set<std::string> joint_names;
  for (const tinyxml2::XMLElement* e = robot->FirstChildElement("joint"); e != nullptr;
       e = e->NextSiblingElement("joint")) {
    const char* name_attr = e->Attribute("name");
    if (name_attr == nullptr || *name_attr == '\0') fail(element_at(*e), "no 'name' attribute");
    const std::string name = name_attr;
    const std::string element = "joint " + quoted(name);
    if (!joint_names.insert(name).second) fail(element, "defined twice");
    const char* type_attr = e->Attribute("type");
    if (type_attr == nullptr) fail(element, "no 'type' attribute");
    const std::string type = type_attr;
    if (kSupportedJointTypes.count(type) == 0) {
      fail(element, "unsupported joint type " + quoted(type) +
                        " (supported: revolute, continuous, prismatic, fixed, floating)");
    }
    auto link_of = [&](const char* tag) {
      const tinyxml2::XMLElement* ref = e->FirstChildElement(tag);
      const char* link = ref != nullptr ? ref->Attribute("link") : nullptr;
      if (link == nullptr) fail(element, std::string("no <") + tag + " link=\"...\"> element");
      if (link_line.count(link) == 0) {
        fail(element, std::string(tag) + " link " + quoted(link) + " is not defined");
      }
      return std::string(link);
    };
    const std::string parent = link_of("parent");
    const std::string child = link_of("child");
    if (parent == child) {
      fail(element, "its parent and child are the same link " + quoted(parent) + " (a kinematic loop)");
    }
    if (type == "revolute" || type == "prismatic") {
      const tinyxml2::XMLElement* limit = e->FirstChildElement("limit");
      if (limit == nullptr) fail(element, type + " joint has no <limit> element");
      std::string missing;
      for (const char* attr : {"lower", "upper", "effort", "velocity"}) {
        if (limit->Attribute(attr) == nullptr) missing += std::string(missing.empty() ? "" : ", ") + attr;
      }
      if (!missing.empty()) fail(element, "<limit> lacks " + missing);
      double lower = 0.0;
      double upper = 0.0;
      if (limit->QueryDoubleAttribute("lower", &lower) == tinyxml2::XML_SUCCESS &&
          limit->QueryDoubleAttribute("upper", &upper) == tinyxml2::XML_SUCCESS && lower > upper) {
        std::ostringstream out;
        out << "<limit> lower " << lower << " is above upper " << upper;
        fail(element, out.str());
      }
    }
    const auto [existing, inserted] = parent_joint_of.emplace(child, name);
    if (!inserted) {
      fail("link " + quoted(child), "is the child of two joints, " + quoted(existing->second) +
                                        " and " + quoted(name) + " (a kinematic loop)");
    }
    children_of[parent].push_back(child);
    tree.joints.push_back(name);
  }

  std::vector<std::string> roots;
  for (const std::string& link : tree.links) {
    if (parent_joint_of.count(link) == 0) roots.push_back(link);
  }
  if (roots.empty()) {
    fail("joint " + quoted(tree.joints.front()), "every link has a parent joint (a kinematic loop)");
  }
  if (roots.size() > 1) {
    fail("link " + quoted(roots[1]), "a second root: links " + quoted(roots[0]) + " and " +
                                         quoted(roots[1]) + " have no parent joint");
  }
  tree.root = roots.front();

  std::unordered_set<std::string> reached{tree.root};
  std::vector<std::string> stack{tree.root};
  while (!stack.empty()) {
    const std::string link = stack.back();
    stack.pop_back();
    for (const std::string& child : children_of[link]) {
      if (reached.insert(child).second) stack.push_back(child);
    }
  }
  for (const std::string& link : tree.links) {
    if (reached.count(link) == 0) {
      fail("joint " + quoted(parent_joint_of.at(link)),
           "closes a kinematic loop (link " + quoted(link) + " is not connected to the root " +
               quoted(tree.root) + ")");
    }
  }
  return tree;
}

// Collects urdfdom's error messages instead of printing them. urdfdom reports the problem first
// and the element it belongs to after, so all of them are kept, in order, on one line.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!errors.empty()) errors += "; ";
    for (const char c : text) errors += c == '\n' ? ' ' : c;
  }
  std::string errors;
};

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& xml, const UrdfError& fail) {
  // console_bridge's handler and level are process-wide.
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  CapturedLog captured;
  const console_bridge::LogLevel previous_level = console_bridge::getLogLevel();
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  console_bridge::useOutputHandler(&captured);
  urdf::ModelInterfaceSharedPtr parsed = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  console_bridge::setLogLevel(previous_level);
  if (!parsed) {
    fail("urdfdom", captured.errors.empty() ? std::string("the URDF could not be parsed") : captured.errors);
  }
  return parsed;
}

Transform to_transform(const urdf::Pose& pose) {
  const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  return {q.normalized().toRotationMatrix(),
          Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z)};
}

LinkSpec to_link_spec(const urdf::Link& link) {
  LinkSpec spec;
  spec.name = link.name;
  if (link.inertial) {
    const urdf::Inertial& in = *link.inertial;
    spec.has_inertial = true;
    spec.mass = in.mass;
    const Transform X_LI = to_transform(in.origin);
    spec.p_LC = X_LI.p;
    Eigen::Matrix3d I_I;
    I_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    spec.I_C = X_LI.R * I_I * X_LI.R.transpose();
  }
  for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
    if (collision && collision->geometry && collision->geometry->type == urdf::Geometry::SPHERE) {
      const auto& sphere = static_cast<const urdf::Sphere&>(*collision->geometry);
      spec.spheres.push_back({to_transform(collision->origin), sphere.radius});
    }
  }
  return spec;
}

JointSpec to_joint_spec(const urdf::Joint& joint) {
  JointSpec spec;
  spec.name = joint.name;
  spec.parent = joint.parent_link_name;
  spec.child = joint.child_link_name;
  spec.X_PJ = to_transform(joint.parent_to_joint_origin_transform);
  spec.axis = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
  switch (joint.type) {
    case urdf::Joint::REVOLUTE: spec.type = JointSpecType::kRevolute; break;
    case urdf::Joint::CONTINUOUS: spec.type = JointSpecType::kContinuous; break;
    case urdf::Joint::PRISMATIC: spec.type = JointSpecType::kPrismatic; break;
    case urdf::Joint::FLOATING: spec.type = JointSpecType::kFloating; break;
    default: spec.type = JointSpecType::kFixed; break;
  }
  if (joint.limits) {
    spec.lower = joint.limits->lower;
    spec.upper = joint.limits->upper;
    spec.effort = joint.limits->effort;
    spec.velocity = joint.limits->velocity;
  }
  if (joint.dynamics) {
    spec.damping = joint.dynamics->damping;
    spec.friction = joint.dynamics->friction;
  }
  return spec;
}

}  // namespace

Model parse_urdf(const std::string& xml, const std::string& source_name, const UrdfOptions& options) {
  const UrdfError fail(source_name);
  const XmlTree xml_tree = check_xml(xml, fail);
  const urdf::ModelInterfaceSharedPtr parsed = parse_with_urdfdom(xml, fail);

  // tinyxml2 passes an unknown entity ("a&b") through as text where urdfdom's parser does not, so
  // a name can come back from urdfdom spelt differently.
  const auto parsed_element = [&](const auto& elements, const char* kind, const std::string& name) -> const auto& {
    const auto it = elements.find(name);
    if (it == elements.end() || !it->second) {
      fail(std::string(kind) + " " + quoted(name), "urdfdom reads this name differently (an '&' in it?)");
    }
    return *it->second;
  };
  TreeSpec tree;
  tree.robot_name = parsed->getName();
  tree.root = xml_tree.root;
  for (const std::string& name : xml_tree.links) {
    tree.links.push_back(to_link_spec(parsed_element(parsed->links_, "link", name)));
  }
  for (const std::string& name : xml_tree.joints) {
    tree.joints.push_back(to_joint_spec(parsed_element(parsed->joints_, "joint", name)));
  }

  try {
    return detail::ModelBuilder::build(tree, {options.fixed_base, options.gravity_W});
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(source_name + ": " + e.what());
  }
}

Model load_urdf(const std::string& path, const UrdfOptions& options) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw std::runtime_error(path + ": file: cannot be read (" + std::strerror(errno) + ")");
  }
  std::ostringstream content;
  content << file.rdbuf();
  return parse_urdf(content.str(), path, options);
}

}  // namespace groove::model
