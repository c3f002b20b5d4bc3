#include "robot/urdf_loader.h"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>
#include <console_bridge/console.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "base/input_error.h"
#include "base/input_file.h"

namespace biped {
namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

Geometry to_geometry(const urdf::Collision& c, const std::string& where) {
  Geometry g;
  g.X_LG = to_isometry(c.origin);
  if (!c.geometry) throw InputError(where + ": collision without geometry");
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      g.type = Geometry::Type::kBox;
      g.box_size_m = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& y = static_cast<const urdf::Cylinder&>(*c.geometry);
      g.type = Geometry::Type::kCylinder;
      g.radius_m = y.radius;
      g.length_m = y.length;
      break;
    }
    case urdf::Geometry::SPHERE: {
      g.type = Geometry::Type::kSphere;
      g.radius_m = static_cast<const urdf::Sphere&>(*c.geometry).radius;
      break;
    }
    default:
      throw InputError(where + ": mesh collision geometry is not supported (use box, cylinder or sphere)");
  }
  return g;
}

// Collects what urdfdom logs (through console_bridge) while it parses, instead of letting it
// print to the console before biped's own message; restores the previous handler on exit.
class CapturedConsole : public console_bridge::OutputHandler {
 public:
  CapturedConsole() { console_bridge::useOutputHandler(this); }
  ~CapturedConsole() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedConsole(const CapturedConsole&) = delete;
  CapturedConsole& operator=(const CapturedConsole&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
    std::string t = text;
    while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
    if (!t.empty()) text_ += (text_.empty() ? "" : "; ") + t;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

}  // namespace

RobotModel parse_urdf(const std::string& xml, const std::string& source_name) {
  urdf::ModelInterfaceSharedPtr m;
  std::string urdfdom_says;
  {
    CapturedConsole console;
    m = urdf::parseURDF(xml);
    urdfdom_says = console.text();
  }
  if (!m) {
    throw InputError(source_name + ": not a parsable URDF (urdfdom rejected it" +
                     (urdfdom_says.empty() ? "" : ": " + urdfdom_says) + ")");
  }
  urdf::LinkConstSharedPtr root = m->getRoot();
  if (!root) throw InputError(source_name + ": URDF has no root link");

  RobotModel model;
  model.name = m->getName();
  model.urdf_xml = xml;

  // Depth-first from the root, children in the order urdfdom lists them (document order):
  // a fixed order, so that every run builds the same tree.
  std::function<void(const urdf::LinkConstSharedPtr&, int, const Eigen::Isometry3d&, int)> visit;
  visit = [&](const urdf::LinkConstSharedPtr& link, int parent_joint, const Eigen::Isometry3d& X_PJ,
              int parent_link) {
    const bool massless = !link->inertial || link->inertial->mass <= 0.0;
    const urdf::JointConstSharedPtr& pj = link->parent_joint;
    if (pj && pj->type == urdf::Joint::FIXED && massless && link->child_links.empty()) {
      model.frames.push_back(Frame{link->name, parent_link, X_PJ});
      return;
    }
    Link l;
    l.name = link->name;
    l.parent_joint = parent_joint;
    if (link->inertial) {
      const urdf::Inertial& in = *link->inertial;
      l.mass_kg = in.mass;
      const Eigen::Isometry3d X_LC = to_isometry(in.origin);
      l.com_m = X_LC.translation();
      Eigen::Matrix3d I_C;
      I_C << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      l.inertia_kgm2 = X_LC.linear() * I_C * X_LC.linear().transpose();
    }
    for (const auto& c : link->collision_array) {
      if (c) l.collisions.push_back(to_geometry(*c, source_name + ": link '" + link->name + "'"));
    }
    const int me = static_cast<int>(model.links.size());
    model.links.push_back(l);
    if (parent_joint >= 0) model.joints[static_cast<std::size_t>(parent_joint)].child_link = me;
    for (const auto& child : link->child_links) {
      const urdf::JointConstSharedPtr& j = child->parent_joint;
      const Eigen::Isometry3d X = to_isometry(j->parent_to_joint_origin_transform);
      const bool child_massless = !child->inertial || child->inertial->mass <= 0.0;
      if (j->type == urdf::Joint::FIXED && child_massless && child->child_links.empty()) {
        visit(child, -1, X, me);
        continue;
      }
      Joint jt;
      jt.name = j->name;
      jt.parent_link = me;
      jt.X_PJ = X;
      if (j->type == urdf::Joint::REVOLUTE) {
        jt.type = Joint::Type::kRevolute;
      } else if (j->type == urdf::Joint::FIXED) {
        jt.type = Joint::Type::kFixed;
      } else {
        throw InputError(source_name + ": joint '" + j->name +
                         "' has an unsupported type (expected revolute or fixed)");
      }
      if (jt.type == Joint::Type::kRevolute) {
        jt.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
        if (jt.axis.norm() < 1e-9) throw InputError(source_name + ": joint '" + j->name + "' has a zero axis");
        jt.axis.normalize();
        if (!j->limits) throw InputError(source_name + ": joint '" + j->name + "' has no <limit>");
        jt.lower_rad = j->limits->lower;
        jt.upper_rad = j->limits->upper;
        jt.velocity_rad_s = j->limits->velocity;
        jt.effort_nm = j->limits->effort;
        if (!(jt.lower_rad < jt.upper_rad) || !(jt.effort_nm > 0.0) || !(jt.velocity_rad_s > 0.0)) {
          std::ostringstream os;
          os << source_name << ": joint '" << j->name << "' limit lower=" << jt.lower_rad
             << " upper=" << jt.upper_rad << " effort=" << jt.effort_nm << " velocity=" << jt.velocity_rad_s
             << " (expected lower < upper, effort > 0, velocity > 0)";
          throw InputError(os.str());
        }
      }
      const int ji = static_cast<int>(model.joints.size());
      model.joints.push_back(jt);
      visit(child, ji, X, me);
    }
  };
  visit(root, -1, Eigen::Isometry3d::Identity(), -1);

  // The 30 actuated joints, by name.
  for (int a = 0; a < kNumJoints; ++a) {
    int found = -1;
    for (std::size_t j = 0; j < model.joints.size(); ++j) {
      if (model.joints[j].name == kJointNames[static_cast<std::size_t>(a)]) found = static_cast<int>(j);
    }
    if (found < 0 || model.joints[static_cast<std::size_t>(found)].type != Joint::Type::kRevolute) {
      throw InputError(source_name + ": required revolute joint '" + kJointNames[static_cast<std::size_t>(a)] +
                       "' is missing");
    }
    model.joints[static_cast<std::size_t>(found)].actuated_index = a;
    model.joint_of_actuated[static_cast<std::size_t>(a)] = found;
  }
  for (const Joint& j : model.joints) {
    if (j.type == Joint::Type::kRevolute && j.actuated_index < 0) {
      throw InputError(source_name + ": joint '" + j.name + "' is not one of the 30 joints this model needs");
    }
  }
  for (const char* f : {FrameNames::kRightAnkleFt, FrameNames::kLeftAnkleFt, FrameNames::kRightSole,
                        FrameNames::kLeftSole, FrameNames::kImu}) {
    if (model.frame_index(f) < 0) {
      throw InputError(source_name + ": required frame '" + std::string(f) +
                       "' is missing (a massless link on a fixed joint)");
    }
  }
  for (const Link& l : model.links) {
    if (!(l.mass_kg > 0.0)) throw InputError(source_name + ": link '" + l.name + "' has no positive mass");
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(l.inertia_kgm2);
    if (es.eigenvalues().minCoeff() <= 0.0) {
      throw InputError(source_name + ": link '" + l.name + "' inertia is not positive definite");
    }
  }
  return model;
}

RobotModel load_urdf_file(const std::string& path) {
  require_regular_input_file(path, "URDF file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open URDF file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_urdf(ss.str(), path);
}

}  // namespace biped
