#include "models/multibody/urdf_parser.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace caper::multibody {
namespace {

// Collects urdfdom's console_bridge messages instead of printing them.
class MessageCapture : public console_bridge::OutputHandler {
 public:
  MessageCapture() { console_bridge::useOutputHandler(this); }
  ~MessageCapture() override { console_bridge::restorePreviousOutputHandler(); }
  MessageCapture(const MessageCapture&) = delete;
  MessageCapture& operator=(const MessageCapture&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty())
      first_error = text;
  }
  std::string first_error;
};

SE3 ToSE3(const urdf::Pose& pose) {
  const Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  return SE3(quat.normalized().toRotationMatrix(),
             Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z));
}

class Builder {
 public:
  Builder(const urdf::ModelInterface& urdf, const std::map<std::string, int>& joint_order,
          const UrdfOptions& options)
      : urdf_(urdf), joint_order_(joint_order), options_(options) {}

  Model Build() {
    const urdf::LinkConstSharedPtr root = urdf_.getRoot();
    if (!root) Fail("no root link");
    // A URDF is a tree: a link that is the child of two joints closes a loop, which urdfdom
    // accepts and the depth-first walk below would follow without end.
    std::map<std::string, std::string> parent_joint;
    for (const auto& [name, joint] : urdf_.joints_) {
      const auto [it, first] = parent_joint.emplace(joint->child_link_name, name);
      if (!first) {
        Fail("link '" + joint->child_link_name + "' is the child of two joints ('" + it->second +
             "' and '" + name + "'): a URDF must be a tree");
      }
    }
    model_.floating_base = options_.floating_base;
    if (options_.floating_base) {
      const int body = AddBody(0, options_.root_joint_name, root->name, JointType::kFree,
                               SE3::Identity(), Eigen::Vector3d::Zero());
      Visit(*root, body, SE3::Identity());
    } else {
      model_.body_name[0] = root->name;
      Visit(*root, 0, SE3::Identity());
    }
    for (int i = 1; i < model_.njoints; ++i) {
      if (!(model_.inertia[i].mass() > 0)) {
        Fail("link '" + model_.body_name[i] + "': no inertial on a moving link");
      }
    }
    FillCoordinates();
    return model_;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error(options_.source_name + ": " + what);
  }

  int AddBody(int parent, const std::string& joint_name, const std::string& link_name,
              JointType type, const SE3& placement, const Eigen::Vector3d& axis) {
    const int index = model_.njoints++;
    model_.parent.push_back(parent);
    model_.joint_type.push_back(type);
    model_.joint_name.push_back(joint_name);
    model_.body_name.push_back(link_name);
    model_.joint_axis.push_back(axis);
    int principal = -1;
    for (int k = 0; k < 3; ++k) {
      if (axis == Eigen::Vector3d::Unit(k)) principal = k;
    }
    model_.principal_axis.push_back(principal);
    model_.joint_placement.push_back(placement);
    model_.inertia.push_back(SpatialInertia::Zero());
    std::vector<int> support = model_.support[parent];
    support.push_back(index);
    model_.support.push_back(support);
    return index;
  }

  void AddInertial(const urdf::Link& link, int body, const SE3& link_in_body) {
    if (!link.inertial) return;
    const urdf::Inertial& in = *link.inertial;
    if (!(in.mass > 0) || !std::isfinite(in.mass)) {
      std::ostringstream os;
      os << "link '" << link.name << "': mass must be positive, got " << in.mass;
      Fail(os.str());
    }
    Eigen::Matrix3d inertia;
    inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!(in.mass <= kMaxLinkMass)) {
      std::ostringstream os;
      os << "link '" << link.name << "': mass " << in.mass << " kg is over the limit of "
         << kMaxLinkMass << " kg";
      Fail(os.str());
    }
    if (!inertia.allFinite()) Fail("link '" + link.name + "': inertia is not finite");
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
    const Eigen::Vector3d moments = eig.eigenvalues();  // ascending
    if (!(moments.minCoeff() > 0)) {
      Fail("link '" + link.name + "': inertia is not positive definite");
    }
    // A rigid body's principal moments satisfy the triangle inequality I3 <= I1 + I2 (equality
    // for a flat body); allow URDF rounding of the printed values.
    if (moments[2] > (moments[0] + moments[1]) * (1.0 + 1e-3) + 1e-12) {
      std::ostringstream os;
      os << "link '" << link.name << "': principal moments of inertia " << moments[0] << ", "
         << moments[1] << ", " << moments[2]
         << " break the triangle inequality (no rigid body has them)";
      Fail(os.str());
    }
    const SE3 com_frame = link_in_body * ToSE3(in.origin);
    const Eigen::Matrix3d& r = com_frame.rotation();
    model_.inertia[body] += SpatialInertia::FromMassComInertia(in.mass, com_frame.translation(),
                                                               r * inertia * r.transpose());
  }

  void AddCollisions(const urdf::Link& link, int body, const SE3& link_in_body) {
    for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
      if (!collision || !collision->geometry) continue;
      CollisionGeometry geometry;
      geometry.link = link.name;
      geometry.name = collision->name;
      geometry.body = body;
      geometry.placement = link_in_body * ToSE3(collision->origin);
      if (collision->geometry->type == urdf::Geometry::SPHERE) {
        geometry.type = GeometryType::kSphere;
        geometry.radius = static_cast<const urdf::Sphere&>(*collision->geometry).radius;
      } else if (collision->geometry->type == urdf::Geometry::BOX) {
        const urdf::Vector3& dim = static_cast<const urdf::Box&>(*collision->geometry).dim;
        geometry.type = GeometryType::kBox;
        geometry.size = Eigen::Vector3d(dim.x, dim.y, dim.z);
      } else {
        continue;  // cylinders and meshes are not used for contact
      }
      model_.collisions.push_back(geometry);
    }
  }

  void Visit(const urdf::Link& link, int body, const SE3& link_in_body) {
    model_.frames.push_back(Frame{link.name, body, link_in_body});
    if (body > 0) AddInertial(link, body, link_in_body);
    AddCollisions(link, body, link_in_body);

    std::vector<urdf::JointSharedPtr> children = link.child_joints;
    std::stable_sort(children.begin(), children.end(),
                     [&](const auto& a, const auto& b) { return Order(a->name) < Order(b->name); });
    for (const urdf::JointSharedPtr& joint : children) {
      const urdf::LinkConstSharedPtr child = urdf_.getLink(joint->child_link_name);
      if (!child) Fail("joint '" + joint->name + "': no child link");
      const SE3 placement = link_in_body * ToSE3(joint->parent_to_joint_origin_transform);
      if (joint->type == urdf::Joint::FIXED) {
        Visit(*child, body, placement);
        continue;
      }
      JointType type;
      switch (joint->type) {
        case urdf::Joint::REVOLUTE:
          type = JointType::kRevolute;
          break;
        case urdf::Joint::CONTINUOUS:
          type = JointType::kContinuous;
          break;
        case urdf::Joint::PRISMATIC:
          type = JointType::kPrismatic;
          break;
        default:
          Fail("joint '" + joint->name + "': unsupported joint type");
      }
      const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (!(axis.norm() > 1e-12)) Fail("joint '" + joint->name + "': zero axis");
      const int child_body =
          AddBody(body, joint->name, child->name, type, placement, axis.normalized());
      limits_.push_back(joint);
      limit_body_.push_back(child_body);
      Visit(*child, child_body, SE3::Identity());
    }
  }

  int Order(const std::string& joint_name) const {
    const auto it = joint_order_.find(joint_name);
    return it == joint_order_.end() ? std::numeric_limits<int>::max() : it->second;
  }

  void FillCoordinates() {
    Model& m = model_;
    m.idx_q.assign(m.njoints, 0);
    m.idx_v.assign(m.njoints, 0);
    m.nq_joint.assign(m.njoints, 0);
    m.nv_joint.assign(m.njoints, 0);
    int nq = 0, nv = 0;
    for (int i = 1; i < m.njoints; ++i) {
      const bool free = m.joint_type[i] == JointType::kFree;
      m.idx_q[i] = nq;
      m.idx_v[i] = nv;
      m.nq_joint[i] = free ? 7 : 1;
      m.nv_joint[i] = free ? 6 : 1;
      nq += m.nq_joint[i];
      nv += m.nv_joint[i];
    }
    m.nq = nq;
    m.nv = nv;
    const double inf = std::numeric_limits<double>::infinity();
    m.damping = Eigen::VectorXd::Zero(nv);
    m.friction = Eigen::VectorXd::Zero(nv);
    m.velocity_limit = Eigen::VectorXd::Constant(nv, inf);
    m.effort_limit = Eigen::VectorXd::Constant(nv, inf);
    m.lower_position_limit = Eigen::VectorXd::Constant(nq, -inf);
    m.upper_position_limit = Eigen::VectorXd::Constant(nq, inf);
    for (std::size_t k = 0; k < limits_.size(); ++k) {
      const urdf::Joint& joint = *limits_[k];
      const int i = limit_body_[k];
      const int iq = m.idx_q[i], iv = m.idx_v[i];
      if (joint.dynamics) {
        m.damping[iv] = joint.dynamics->damping;
        m.friction[iv] = joint.dynamics->friction;
      }
      if (joint.limits) {
        if (joint.limits->velocity > 0) m.velocity_limit[iv] = joint.limits->velocity;
        if (joint.limits->effort > 0) m.effort_limit[iv] = joint.limits->effort;
        if (joint.type != urdf::Joint::CONTINUOUS) {
          if (!(joint.limits->lower <= joint.limits->upper)) {
            std::ostringstream os;
            os << "joint '" << joint.name << "': lower limit " << joint.limits->lower
               << " is above the upper limit " << joint.limits->upper;
            Fail(os.str());
          }
          m.lower_position_limit[iq] = joint.limits->lower;
          m.upper_position_limit[iq] = joint.limits->upper;
        }
      }
    }
  }

  const urdf::ModelInterface& urdf_;
  const std::map<std::string, int>& joint_order_;
  const UrdfOptions& options_;
  Model model_;
  std::vector<urdf::JointSharedPtr> limits_;
  std::vector<int> limit_body_;
};

// A small XML scanner (tags, attributes, comments, declarations; no DTDs): checks that the tags
// nest (reporting the line of the first fault) and returns the <joint> children of <robot> in
// document order with their name and type. urdfdom then does the semantic parsing; this scanner
// exists because urdfdom keeps joints in an alphabetical map and reports XML errors without a line.
struct XmlJoint {
  std::string name, type;
};

std::vector<XmlJoint> ScanJoints(const std::string& xml, const std::string& source) {
  std::vector<XmlJoint> joints;
  std::vector<std::string> open;
  std::size_t pos = 0;
  auto line_at = [&](std::size_t at) {
    return 1 +
           std::count(xml.begin(), xml.begin() + static_cast<long>(std::min(at, xml.size())), '\n');
  };
  auto fail = [&](std::size_t at, const std::string& what) {
    throw std::runtime_error(source + ": malformed XML at line " + std::to_string(line_at(at)) +
                             ": " + what);
  };
  bool seen_root = false;
  while ((pos = xml.find('<', pos)) != std::string::npos) {
    const std::size_t tag_start = pos;
    if (xml.compare(pos, 4, "<!--") == 0) {
      const std::size_t close = xml.find("-->", pos + 4);
      if (close == std::string::npos) fail(tag_start, "unterminated comment");
      pos = close + 3;
      continue;
    }
    if (xml.compare(pos, 2, "<?") == 0 || xml.compare(pos, 2, "<!") == 0) {
      const std::size_t close = xml.find('>', pos);
      if (close == std::string::npos) fail(tag_start, "unterminated declaration");
      pos = close + 1;
      continue;
    }
    // Find the end of the tag, skipping quoted attribute values.
    std::size_t end = pos + 1;
    char quote = 0;
    for (; end < xml.size(); ++end) {
      const char ch = xml[end];
      if (quote) {
        if (ch == quote) quote = 0;
      } else if (ch == '"' || ch == '\'') {
        quote = ch;
      } else if (ch == '>') {
        break;
      } else if (ch == '<') {
        fail(end, "'<' inside a tag");
      }
    }
    if (end >= xml.size()) fail(tag_start, "unterminated tag");
    std::string body = xml.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    // "</>" is closing, not also self-closing (its one '/' must not be removed twice).
    const bool closing = !body.empty() && body[0] == '/';
    if (closing) body.erase(0, 1);
    const bool self_closing = !closing && !body.empty() && body.back() == '/';
    if (self_closing) body.pop_back();
    const std::size_t name_end = body.find_first_of(" \t\r\n");
    const std::string name = body.substr(0, name_end);
    if (name.empty()) fail(tag_start, "empty tag name");
    if (closing) {
      if (open.empty() || open.back() != name) {
        fail(tag_start, "closing tag </" + name + "> does not match " +
                            (open.empty() ? std::string("anything") : "<" + open.back() + ">"));
      }
      open.pop_back();
      continue;
    }
    if (open.empty()) {
      if (seen_root) fail(tag_start, "more than one root element");
      seen_root = true;
    }
    if (open.size() == 1 && open[0] == "robot" && name == "joint") {
      static const std::regex kAttribute(R"re(([A-Za-z_:][\w:.-]*)\s*=\s*("([^"]*)"|'([^']*)'))re");
      XmlJoint joint;
      for (auto it = std::sregex_iterator(body.begin(), body.end(), kAttribute);
           it != std::sregex_iterator(); ++it) {
        const std::string value = (*it)[3].matched ? (*it)[3].str() : (*it)[4].str();
        if ((*it)[1] == "name") joint.name = value;
        if ((*it)[1] == "type") joint.type = value;
      }
      joints.push_back(joint);
    }
    if (!self_closing) open.push_back(name);
    if (open.size() > kMaxXmlDepth) {
      fail(tag_start, "elements nested deeper than " + std::to_string(kMaxXmlDepth));
    }
  }
  if (!open.empty()) fail(xml.size(), "unclosed <" + open.back() + ">");
  if (!seen_root) fail(0, "no root element");
  return joints;
}

// The order of the <joint> elements under <robot>; also rejects unknown joint types with a clear
// message (urdfdom's is generic).
std::map<std::string, int> ReadJointOrder(const std::string& xml, const std::string& source) {
  std::map<std::string, int> order;
  int index = 0;
  for (const XmlJoint& joint : ScanJoints(xml, source)) {
    if (joint.type == "floating" || joint.type == "planar") {
      throw std::runtime_error(source + ": joint '" + joint.name + "': unsupported joint type '" +
                               joint.type + "'");
    }
    if (joint.type != "revolute" && joint.type != "continuous" && joint.type != "prismatic" &&
        joint.type != "fixed") {
      throw std::runtime_error(source + ": joint '" + joint.name + "': unknown joint type '" +
                               joint.type + "'");
    }
    order.emplace(joint.name, index++);
  }
  return order;
}

}  // namespace

Model ModelFromUrdfString(const std::string& xml, const UrdfOptions& options) {
  const std::map<std::string, int> order = ReadJointOrder(xml, options.source_name);
  urdf::ModelInterfaceSharedPtr urdf;
  std::string reason;
  {
    MessageCapture capture;
    urdf = urdf::parseURDF(xml);
    reason = capture.first_error;
  }
  if (!urdf) {
    throw std::runtime_error(options.source_name + ": invalid URDF" +
                             (reason.empty() ? std::string() : ": " + reason));
  }
  return Builder(*urdf, order, options).Build();
}

Model ModelFromUrdfFile(const std::string& path, const UrdfOptions& options) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxUrdfBytes) {
    throw std::runtime_error(path + ": the URDF has " + std::to_string(bytes) +
                             " bytes, over the limit of " + std::to_string(kMaxUrdfBytes));
  }
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  UrdfOptions file_options = options;
  file_options.source_name = path;
  return ModelFromUrdfString(buffer.str(), file_options);
}

}  // namespace caper::multibody
