#include "sim/simulation.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <ode/threading_impl.h>

#include "base/input_error.h"

namespace biped::sim {
namespace {

/// Mass properties of a link (or of what is left of it above a sole plate).
struct LinkMass {
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();
};

double steady_now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Adds the time since the last lap to a part's total, when profiling.
class PartClock {
 public:
  explicit PartClock(bool on) : on_(on), last_s_(on ? steady_now_s() : 0.0) {}
  void lap(double& total_s) {
    if (!on_) return;
    const double now = steady_now_s();
    total_s += now - last_s_;
    last_s_ = now;
  }

 private:
  bool on_;
  double last_s_;
};

// ODE's messages (solver warnings such as "LCP internal error") go to stderr as ODE prints them
// and are counted for the simulation stepping on this thread.
thread_local std::uint64_t* t_solver_messages = nullptr;

void count_ode_message(int number, const char* format, va_list args) {
  std::fprintf(stderr, "ODE Message %d: ", number);
  std::vfprintf(stderr, format, args);
  std::fprintf(stderr, "\n");
  if (t_solver_messages != nullptr) ++*t_solver_messages;
}

// ODE must be initialised once per process and its per-thread data allocated in every thread
// that steps a world (so simulations on several threads do not interfere).
void ensure_ode_ready() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetMessageHandler(&count_ode_message);
  });
  thread_local bool allocated = false;
  if (!allocated) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    allocated = true;
  }
}

Eigen::Isometry3d body_pose(dBodyID b) {
  const dReal* p = dBodyGetPosition(b);
  const dReal* r = dBodyGetRotation(b);  // 3x4 row-major
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  Eigen::Matrix3d R;
  R << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  X.linear() = R;
  return X;
}

void set_body_pose(dBodyID b, const Eigen::Isometry3d& X) {
  dBodySetPosition(b, X.translation().x(), X.translation().y(), X.translation().z());
  dMatrix3 R;
  const Eigen::Matrix3d& m = X.linear();
  for (int i = 0; i < 3; ++i) {
    R[4 * i + 0] = m(i, 0);
    R[4 * i + 1] = m(i, 1);
    R[4 * i + 2] = m(i, 2);
    R[4 * i + 3] = 0.0;
  }
  dBodySetRotation(b, R);
  dBodySetLinearVel(b, 0, 0, 0);
  dBodySetAngularVel(b, 0, 0, 0);
}

Eigen::Vector3d vec(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

}  // namespace

void ContactParams::validate() const { params::check(*this, "sim.contact"); }

void ServoParams::validate() const { params::check(*this, "sim.servo"); }

void NoiseParams::validate() const { params::check(*this, "sim.noise"); }

void FootComplianceParams::validate() const { params::check(*this, "sim.foot_compliance"); }

void SimParams::validate() const {
  params::check(*this, kKeyPrefix);
  if (contact.friction_bound == "pyramid" && (stepper != "tree_step" || foot_compliance.enabled)) {
    throw InputError("sim.contact.friction_bound = pyramid: only the tree stepper solves friction that way; it needs "
                     "sim.stepper = tree_step (now " + stepper + ") and the rigid foot (sim.foot_compliance.enabled = " +
                     (foot_compliance.enabled ? "true" : "false") + ")");
  }
  const double n = kControlPeriod_s / physics_step_s;
  if (std::fabs(n - std::round(n)) > 1e-9) {
    std::ostringstream os;
    os << "sim.physics_step_s = " << physics_step_s << ": the control period 0.005 s must be a whole multiple of it";
    throw InputError(os.str());
  }
}

Simulation::Simulation(const RobotModel& model, const SimSetup& setup)
    : model_(model), setup_(setup), rng_(setup.seed) {
  setup_.params.validate();
  ensure_ode_ready();
  dRandSetSeed(static_cast<unsigned long>(setup_.seed));
  substeps_ = static_cast<int>(std::lround(kControlPeriod_s / setup_.params.physics_step_s));
  unbounded_servos_ = setup_.params.stepper != "quick_step" && !setup_.params.servo.always_bounded;

  foot_link_ = {model_.frame(FrameNames::kRightSole).link, model_.frame(FrameNames::kLeftSole).link};
  ft_frame_ = {model_.frame_index(FrameNames::kRightAnkleFt), model_.frame_index(FrameNames::kLeftAnkleFt)};
  sole_frame_ = {model_.frame_index(FrameNames::kRightSole), model_.frame_index(FrameNames::kLeftSole)};
  imu_frame_ = model_.frame_index(FrameNames::kImu);
  locked_q_ = setup_.initial_q_rad;
  command_.q_des_rad = setup_.initial_q_rad;
  previous_command_ = command_;

  world_ = dWorldCreate();
  // A threading implementation of this world's own: the library's shared default is not safe
  // when worlds step on several threads at once.
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
  dWorldSetGravity(world_, 0, 0, -setup_.params.gravity_m_s2);
  dWorldSetContactSurfaceLayer(world_, setup_.params.contact.surface_layer_m);
  dWorldSetContactMaxCorrectingVel(world_, setup_.params.contact.max_correcting_vel_m_s);
  dWorldSetQuickStepNumIterations(world_, setup_.params.quick_step_iterations);
  dWorldSetAutoDisableFlag(world_, 0);
  robot_space_ = dSimpleSpaceCreate(nullptr);
  env_space_ = dSimpleSpaceCreate(nullptr);
  contact_group_ = dJointGroupCreate(0);
  terrain_ = std::make_unique<Terrain>(env_space_, setup_.terrain);

  build_bodies();
  place_initial();
  // The tree stepper simulates hinges: the compliant foot's joints are dWorldStep's (the same
  // equations, so only the speed differs).
  if (setup_.params.stepper == "tree_step" && !setup_.params.foot_compliance.enabled) {
    std::vector<dBodyID> bodies;
    for (const BodyInfo& b : bodies_) bodies.push_back(b.body);
    std::vector<dJointID> hinges;
    std::vector<dJointFeedback*> feedback;
    for (std::size_t i = 0; i < hinges_.size(); ++i) {
      hinges.push_back(hinges_[i].joint);
      feedback.push_back(&hinge_feedback_[i]);
    }
    try {
      tree_ = std::make_unique<TreeStepper>(world_, bodies, hinges, feedback,
                                            setup_.params.contact.friction_bound == "pyramid"
                                                ? TreeStepper::Friction::kFinalNormalForces
                                                : TreeStepper::Friction::kFirstNormalForces);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("sim.stepper = tree_step: the model's bodies and hinges are not a tree (") + e.what() +
                       "); use sim.stepper = world_step");
    }
    tree_contacts_.reserve(feedback_.size());
  }
  sample_sensors();
  sample_truth();
}

Simulation::~Simulation() {
  ensure_ode_ready();
  dJointGroupDestroy(contact_group_);
  terrain_.reset();
  for (dGeomID g : robot_geoms_) dGeomDestroy(g);
  dSpaceDestroy(robot_space_);
  dSpaceDestroy(env_space_);
  dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
  dWorldDestroy(world_);
  dThreadingFreeImplementation(threading_);
}

bool Simulation::link_rigid_to_parent(std::size_t link) const {
  const int pj = model_.links.at(link).parent_joint;
  if (pj < 0) return false;
  const int parent = model_.joints[static_cast<std::size_t>(pj)].parent_link;
  return body_of_link_[link] == body_of_link_[static_cast<std::size_t>(parent)];
}

double Simulation::time_s() const {
  return static_cast<double>(tick_ * kControlPeriod_ns) * 1e-9;
}

void Simulation::build_bodies() {
  const std::size_t nl = model_.links.size();
  const bool locked = setup_.upper_body == UpperBody::kLocked;
  body_of_link_.assign(nl, -1);
  X_body_link_fixed_.assign(nl, Eigen::Isometry3d::Identity());

  // Which body each link belongs to: its own, or the waist's when the upper body is locked.
  for (std::size_t l = 0; l < nl; ++l) {
    if (locked && is_upper_body_link(model_, static_cast<int>(l))) {
      body_of_link_[l] = body_of_link_[0];
      continue;
    }
    body_of_link_[l] = static_cast<int>(bodies_.size());
    BodyInfo b;
    b.link = static_cast<int>(l);
    bodies_.push_back(b);
  }
  // HRP-2's shock absorber: each sole plate its own body, following its foot link's frame, its
  // centre at the sole box's (sim.foot_compliance).
  const FootComplianceParams& fc = setup_.params.foot_compliance;
  for (int f = 0; fc.enabled && f < 2; ++f) {
    const Link& foot = model_.links[static_cast<std::size_t>(foot_link_[static_cast<std::size_t>(f)])];
    const Geometry* box = nullptr;
    for (const Geometry& g : foot.collisions) {
      if (g.type == Geometry::Type::kBox) box = &g;
    }
    if (box == nullptr || !box->X_LG.linear().isIdentity(1e-9) || foot.mass_kg <= fc.sole_plate_mass_kg) {
      throw InputError("sim.foot_compliance.enabled = true: the foot link '" + foot.name +
                       "' needs one box collision aligned with the link frame and more mass than "
                       "sim.foot_compliance.sole_plate_mass_kg");
    }
    plate_body_[static_cast<std::size_t>(f)] = static_cast<int>(bodies_.size());
    BodyInfo b;
    b.link = foot_link_[static_cast<std::size_t>(f)];
    b.com_in_link = box->X_LG.translation();
    b.plate_of_foot = f;
    bodies_.push_back(b);
  }

  // A link's mass, centre and inertia (about its centre, link frame), without the sole plate's
  // share when its foot is compliant: the plate takes its mass as a uniform box at the sole
  // box's centre; what stays keeps the link's total mass, centre and inertia together with it.
  const auto link_mass_above_plate = [&](std::size_t l) {
    LinkMass lm{model_.links[l].mass_kg, model_.links[l].com_m, model_.links[l].inertia_kgm2};
    for (int f = 0; f < 2; ++f) {
      const int pb = plate_body_[static_cast<std::size_t>(f)];
      if (pb < 0 || static_cast<int>(l) != foot_link_[static_cast<std::size_t>(f)]) continue;
      const double mp = fc.sole_plate_mass_kg;
      const Eigen::Vector3d cp = bodies_[static_cast<std::size_t>(pb)].com_in_link;
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      for (const Geometry& g : model_.links[l].collisions) {
        if (g.type == Geometry::Type::kBox) e = g.box_size_m;
      }
      const Eigen::Matrix3d Ip = (mp / 12.0) * Eigen::Vector3d(e.y() * e.y() + e.z() * e.z(), e.x() * e.x() + e.z() * e.z(),
                                                             e.x() * e.x() + e.y() * e.y()).asDiagonal();
      const auto shift = [](double m, const Eigen::Vector3d& d) {
        return Eigen::Matrix3d(m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
      };
      LinkMass rest;
      rest.mass_kg = lm.mass_kg - mp;
      rest.com_m = (lm.mass_kg * lm.com_m - mp * cp) / rest.mass_kg;
      rest.inertia_kgm2 = lm.inertia_kgm2 - Ip - shift(mp, cp - lm.com_m) - shift(rest.mass_kg, rest.com_m - lm.com_m);
      // The link's inertia may be too small to hold the plate's: keep what stays physical.
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(rest.inertia_kgm2);
      if (es.eigenvalues().minCoeff() <= 0.0) rest.inertia_kgm2 = lm.inertia_kgm2 * (rest.mass_kg / lm.mass_kg);
      lm = rest;
    }
    return lm;
  };

  // Relative link poses in the initial posture (used for fusing and for fused links' poses).
  const std::vector<Eigen::Isometry3d> X0 =
      link_poses(model_, Eigen::Isometry3d::Identity(), setup_.initial_q_rad);

  for (std::size_t bi = 0; bi < bodies_.size(); ++bi) {
    BodyInfo& b = bodies_[bi];
    const Eigen::Isometry3d X_W_owner_inv = X0[static_cast<std::size_t>(b.link)].inverse();
    // Combined mass, centre of mass and inertia in the owner link frame.
    double mass = 0.0;
    Eigen::Vector3d mc = Eigen::Vector3d::Zero();
    if (b.plate_of_foot >= 0) {
      // The sole plate: a uniform box of the plate's mass (b.com_in_link is its centre).
      b.body = dBodyCreate(world_);
      const Geometry* box = nullptr;
      for (const Geometry& g : model_.links[static_cast<std::size_t>(b.link)].collisions) {
        if (g.type == Geometry::Type::kBox) box = &g;
      }
      const Eigen::Vector3d e = box->box_size_m;
      dMass m;
      dMassSetBoxTotal(&m, fc.sole_plate_mass_kg, e.x(), e.y(), e.z());
      dBodySetMass(b.body, &m);
      dBodySetGyroscopicMode(b.body, 1);
      continue;
    }
    for (std::size_t l = 0; l < nl; ++l) {
      if (body_of_link_[l] != static_cast<int>(bi)) continue;
      X_body_link_fixed_[l] = X_W_owner_inv * X0[l];
      const LinkMass lm = link_mass_above_plate(l);
      mass += lm.mass_kg;
      mc += lm.mass_kg * (X_body_link_fixed_[l] * lm.com_m);
    }
    const Eigen::Vector3d com = mc / mass;
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    for (std::size_t l = 0; l < nl; ++l) {
      if (body_of_link_[l] != static_cast<int>(bi)) continue;
      const LinkMass lm = link_mass_above_plate(l);
      const Eigen::Matrix3d R = X_body_link_fixed_[l].linear();
      const Eigen::Vector3d d = X_body_link_fixed_[l] * lm.com_m - com;
      I += R * lm.inertia_kgm2 * R.transpose() +
           lm.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    b.com_in_link = com;
    b.body = dBodyCreate(world_);
    dMass m;
    dMassSetParameters(&m, mass, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
    dBodySetMass(b.body, &m);
    dBodySetGyroscopicMode(b.body, 1);
  }

  // Collision geometry, attached with its offset from the body's centre of mass.
  geom_tags_.reserve(64);
  for (std::size_t l = 0; l < nl; ++l) {
    const int bi = body_of_link_[l];
    int foot = -1;
    if (static_cast<int>(l) == foot_link_[kRight]) foot = kRight;
    if (static_cast<int>(l) == foot_link_[kLeft]) foot = kLeft;
    for (const Geometry& g : model_.links[l].collisions) {
      dGeomID geom = nullptr;
      switch (g.type) {
        case Geometry::Type::kBox:
          geom = dCreateBox(robot_space_, g.box_size_m.x(), g.box_size_m.y(), g.box_size_m.z());
          break;
        case Geometry::Type::kCylinder:
          geom = dCreateCylinder(robot_space_, g.radius_m, g.length_m);
          break;
        case Geometry::Type::kCapsule:
          geom = dCreateCapsule(robot_space_, g.radius_m, g.length_m);
          break;
        case Geometry::Type::kSphere:
          geom = dCreateSphere(robot_space_, g.radius_m);
          break;
      }
      // A foot's geometry belongs to its sole plate when the foot is compliant.
      const int gb = foot >= 0 && plate_body_[static_cast<std::size_t>(foot)] >= 0 ? plate_body_[static_cast<std::size_t>(foot)] : bi;
      dGeomSetBody(geom, bodies_[static_cast<std::size_t>(gb)].body);
      Eigen::Isometry3d X_B_G = Eigen::Isometry3d::Identity();
      X_B_G.translation() = -bodies_[static_cast<std::size_t>(gb)].com_in_link;
      X_B_G = X_B_G * X_body_link_fixed_[l] * g.X_LG;
      dGeomSetOffsetPosition(geom, X_B_G.translation().x(), X_B_G.translation().y(), X_B_G.translation().z());
      dMatrix3 R;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) R[4 * i + j] = X_B_G.linear()(i, j);
        R[4 * i + 3] = 0.0;
      }
      dGeomSetOffsetRotation(geom, R);
      robot_geoms_.push_back(geom);
      geom_tags_.push_back(GeomTag{foot, gb});
    }
  }
  for (std::size_t i = 0; i < robot_geoms_.size(); ++i) dGeomSetData(robot_geoms_[i], &geom_tags_[i]);
  const std::size_t capacity = robot_geoms_.size() * static_cast<std::size_t>(setup_.params.contact.max_contacts_per_pair) * 4;
  feedback_.resize(capacity);
  feedback_foot_.resize(capacity);
  feedback_point_.resize(capacity);
  feedback_body_.resize(capacity);
  pending_contacts_.reserve(capacity);
}

Eigen::Isometry3d Simulation::body_link_pose(int body) const {
  const BodyInfo& b = bodies_[static_cast<std::size_t>(body)];
  Eigen::Isometry3d X = body_pose(b.body);
  X.translation() -= X.linear() * b.com_in_link;
  return X;
}

void Simulation::place_initial() {
  // Spawn height: lift the robot so that the lowest point of either sole box rests on the
  // terrain below it (plus the configured clearance).
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() << setup_.initial_waist_xy_m.x(), setup_.initial_waist_xy_m.y(), 0.0;
  const std::vector<Eigen::Isometry3d> Xq = link_poses(model_, X_WB, setup_.initial_q_rad);
  double lift = -1e9;
  for (int f = 0; f < 2; ++f) {
    const int l = foot_link_[static_cast<std::size_t>(f)];
    for (const Geometry& g : model_.links[static_cast<std::size_t>(l)].collisions) {
      if (g.type != Geometry::Type::kBox) continue;
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner(((c & 1) ? 0.5 : -0.5) * g.box_size_m.x(),
                                     ((c & 2) ? 0.5 : -0.5) * g.box_size_m.y(),
                                     ((c & 4) ? 0.5 : -0.5) * g.box_size_m.z());
        const Eigen::Vector3d p = Xq[static_cast<std::size_t>(l)] * (g.X_LG * corner);
        lift = std::max(lift, terrain_height_at(setup_.terrain, p.x(), p.y()) - p.z());
      }
    }
  }
  X_WB.translation().z() = lift + setup_.params.spawn_clearance_m;

  // Hinges are created with the bodies at zero joint angles (ODE measures hinge angles from the
  // relative orientation at creation), then the bodies are moved to the initial posture once,
  // before time starts.
  std::array<double, kNumJoints> zero{};
  const std::vector<Eigen::Isometry3d> X0 = link_poses(model_, X_WB, zero);
  for (std::size_t bi = 0; bi < bodies_.size(); ++bi) {
    Eigen::Isometry3d X = X0[static_cast<std::size_t>(bodies_[bi].link)];
    X.translation() += X.linear() * bodies_[bi].com_in_link;
    set_body_pose(bodies_[bi].body, X);
  }
  hinge_of_actuated_.fill(-1);
  hinge_feedback_.assign(model_.joints.size(), dJointFeedback{});  // never reallocated: ODE keeps pointers
  for (std::size_t ji = 0; ji < model_.joints.size(); ++ji) {
    const Joint& j = model_.joints[ji];
    const int child_body = body_of_link_[static_cast<std::size_t>(j.child_link)];
    const int parent_body = body_of_link_[static_cast<std::size_t>(j.parent_link)];
    if (child_body == parent_body) continue;  // fused (locked upper body)
    const Eigen::Isometry3d& Xc = X0[static_cast<std::size_t>(j.child_link)];
    dJointID h = nullptr;
    if (j.type == Joint::Type::kFixed) {
      h = dJointCreateFixed(world_, nullptr);
      dJointAttach(h, bodies_[static_cast<std::size_t>(parent_body)].body, bodies_[static_cast<std::size_t>(child_body)].body);
      dJointSetFixed(h);
      continue;
    }
    h = dJointCreateHinge(world_, nullptr);
    dJointAttach(h, bodies_[static_cast<std::size_t>(parent_body)].body, bodies_[static_cast<std::size_t>(child_body)].body);
    dJointSetHingeAnchor(h, Xc.translation().x(), Xc.translation().y(), Xc.translation().z());
    // ODE measures the hinge angle of body1 (the parent) relative to body2 about the axis, the
    // opposite of the URDF convention: give it the negated axis so that angles, rates, stops and
    // motor velocities all read in URDF sign.
    const Eigen::Vector3d axis = -(Xc.linear() * j.axis);
    dJointSetHingeAxis(h, axis.x(), axis.y(), axis.z());
    dJointSetHingeParam(h, dParamLoStop, j.lower_rad);
    dJointSetHingeParam(h, dParamHiStop, j.upper_rad);
    dJointSetHingeParam(h, dParamFMax, j.effort_nm * setup_.params.servo.effort_scale);
    dJointSetHingeParam(h, dParamVel, 0.0);
    for (int f = 0; f < 2; ++f) {
      if (j.child_link == foot_link_[static_cast<std::size_t>(f)]) {
        ankle_hinge_[static_cast<std::size_t>(f)] = h;
        ankle_hinge_index_[static_cast<std::size_t>(f)] = static_cast<int>(hinges_.size());
      }
    }
    dJointSetFeedback(h, &hinge_feedback_[hinges_.size()]);
    HingeInfo info;
    info.joint = h;
    info.actuated = j.actuated_index;
    info.effort_nm = j.effort_nm * setup_.params.servo.effort_scale;
    info.velocity_limit_rad_s = j.velocity_rad_s;
    info.lower_rad = j.lower_rad;
    info.upper_rad = j.upper_rad;
    info.bounded = true;
    hinge_of_actuated_[static_cast<std::size_t>(j.actuated_index)] = static_cast<int>(hinges_.size());
    hinges_.push_back(info);
  }
  // The shock absorbers: a prismatic-universal joint from the foot (body 1) to its sole plate
  // (body 2) at the middle of the plate's top face, free vertically and in roll and pitch; each
  // free axis held at 0 by a stop whose ERP and CFM make it a spring and a damper, solved
  // implicitly (ERP = h k / (h k + d), CFM = 1 / (h k + d)); stops at both ends at once are one
  // unbounded row.
  const FootComplianceParams& fc = setup_.params.foot_compliance;
  for (int f = 0; f < 2; ++f) {
    const int pb = plate_body_[static_cast<std::size_t>(f)];
    if (pb < 0) continue;
    const int l = foot_link_[static_cast<std::size_t>(f)];
    const Eigen::Isometry3d& X = X0[static_cast<std::size_t>(l)];
    const BodyInfo& plate = bodies_[static_cast<std::size_t>(pb)];
    double half_height = 0.0;
    for (const Geometry& g : model_.links[static_cast<std::size_t>(l)].collisions) {
      if (g.type == Geometry::Type::kBox) half_height = 0.5 * g.box_size_m.z();
    }
    const Eigen::Vector3d anchor = X * (plate.com_in_link + Eigen::Vector3d(0, 0, half_height));
    const Eigen::Vector3d ax = X.linear().col(0), ay = X.linear().col(1), az = X.linear().col(2);
    dJointID j = dJointCreatePU(world_, nullptr);
    dJointAttach(j, bodies_[static_cast<std::size_t>(body_of_link_[static_cast<std::size_t>(l)])].body, plate.body);
    dJointSetPUAnchor(j, anchor.x(), anchor.y(), anchor.z());
    dJointSetPUAxis1(j, ax.x(), ax.y(), ax.z());
    dJointSetPUAxis2(j, ay.x(), ay.y(), ay.z());
    dJointSetPUAxisP(j, az.x(), az.y(), az.z());
    const double h = setup_.params.physics_step_s;
    const auto spring = [&](int group, double k, double d) {
      const int g = group * dParamGroup;
      dJointSetPUParam(j, dParamHiStop + g, 0.0);
      dJointSetPUParam(j, dParamLoStop + g, 0.0);
      dJointSetPUParam(j, dParamStopERP + g, h * k / (h * k + d));
      dJointSetPUParam(j, dParamStopCFM + g, 1.0 / (h * k + d));
      dJointSetPUParam(j, dParamBounce + g, 0.0);
    };
    spring(0, fc.rotational_stiffness_nm_rad, fc.rotational_damping_nms_rad);  // roll (axis 1)
    spring(1, fc.rotational_stiffness_nm_rad, fc.rotational_damping_nms_rad);  // pitch (axis 2)
    spring(2, fc.vertical_stiffness_n_m, fc.vertical_damping_ns_m);            // vertical (prismatic)
    dJointSetFeedback(j, &bush_feedback_[static_cast<std::size_t>(f)]);
    bush_joint_[static_cast<std::size_t>(f)] = j;
  }
  const std::vector<Eigen::Isometry3d> Xi = link_poses(model_, X_WB, setup_.initial_q_rad);
  for (std::size_t bi = 0; bi < bodies_.size(); ++bi) {
    Eigen::Isometry3d X = Xi[static_cast<std::size_t>(bodies_[bi].link)];
    X.translation() += X.linear() * bodies_[bi].com_in_link;
    set_body_pose(bodies_[bi].body, X);
  }
  imu_velocity_start_ = imu_velocity_world();
}

Eigen::Vector3d Simulation::imu_velocity_world() const {
  const Frame& f = model_.frames[static_cast<std::size_t>(imu_frame_)];
  const int bi = body_of_link_[static_cast<std::size_t>(f.link)];
  const Eigen::Isometry3d X = body_link_pose(bi) * X_body_link_fixed_[static_cast<std::size_t>(f.link)] * f.X_LF;
  dVector3 v;
  dBodyGetPointVel(bodies_[static_cast<std::size_t>(bi)].body, X.translation().x(), X.translation().y(),
                   X.translation().z(), v);
  return vec(v);
}

void Simulation::set_test_push_on_waist(const Eigen::Vector3d& force_W_n, const Eigen::Vector3d& point_W_m) {
  push_active_ = true;
  push_force_ = force_W_n;
  push_point_ = point_W_m;
}

void Simulation::near_callback(void* data, dGeomID o1, dGeomID o2) {
  auto* self = static_cast<Simulation*>(data);
  dGeomID robot = o1, env = o2;
  if (dGeomGetBody(robot) == nullptr) std::swap(robot, env);
  if (dGeomGetBody(robot) == nullptr) return;
  const GeomTag* tag = static_cast<const GeomTag*>(dGeomGetData(robot));
  dContactGeom cg[64];
  const int n = dCollide(robot, env, self->setup_.params.contact.max_contacts_per_pair, cg, sizeof(dContactGeom));
  for (int i = 0; i < n; ++i) {
    // dCollide's normal points from its second argument into its first; body1 = robot.
    PendingContact c{cg[i], dGeomGetBody(robot), tag->foot, tag->body};
    if (!self->merge_duplicate_contact(c)) self->pending_contacts_.push_back(c);
  }
}

bool Simulation::merge_duplicate_contact(const PendingContact& c) {
  for (PendingContact& kept : pending_contacts_) {
    if (kept.body != c.body) continue;
    const Eigen::Vector3d dp = vec(kept.geom.pos) - vec(c.geom.pos);
    if (dp.norm() >= kDuplicateContactDistance_m) continue;
    if (vec(kept.geom.normal).dot(vec(c.geom.normal)) < kDuplicateContactNormalCos) continue;
    if (c.geom.depth > kept.geom.depth) kept = c;
    return true;
  }
  return false;
}

void Simulation::create_contact_joints() {
  const ContactParams& cp = setup_.params.contact;
  const double h = setup_.params.physics_step_s;
  const double erp = h * cp.stiffness_n_m / (h * cp.stiffness_n_m + cp.damping_ns_m);
  const double cfm = 1.0 / (h * cp.stiffness_n_m + cp.damping_ns_m);
  tree_contacts_.clear();
  for (const PendingContact& p : pending_contacts_) {
    if (feedback_used_ >= static_cast<int>(feedback_.size())) break;  // capacity sized generously
    if (tree_) {
      const std::size_t k = static_cast<std::size_t>(feedback_used_++);
      TreeContact t;
      t.geom = p.geom;
      t.body = p.body;
      t.mu = cp.friction_mu;
      t.soft_erp = erp;
      t.soft_cfm = cfm;
      t.feedback = &feedback_[k];
      tree_contacts_.push_back(t);
      feedback_foot_[k] = p.foot;
      feedback_body_[k] = p.body;
      feedback_point_[k] = vec(p.geom.pos);
      continue;
    }
    dContact c{};
    c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    c.surface.mu = cp.friction_mu;
    c.surface.soft_erp = erp;
    c.surface.soft_cfm = cfm;
    c.geom = p.geom;
    dJointID j = dJointCreateContact(world_, contact_group_, &c);
    dJointAttach(j, p.robot_body, nullptr);
    const std::size_t k = static_cast<std::size_t>(feedback_used_++);
    dJointSetFeedback(j, &feedback_[k]);
    feedback_foot_[k] = p.foot;
    feedback_body_[k] = p.body;
    feedback_point_[k] = vec(p.geom.pos);
  }
}

void Simulation::save_bodies() {
  saved_bodies_.resize(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const dBodyID b = bodies_[i].body;
    BodyState& st = saved_bodies_[i];
    std::copy_n(dBodyGetPosition(b), 3, st.position);
    std::copy_n(dBodyGetQuaternion(b), 4, st.quaternion);
    std::copy_n(dBodyGetLinearVel(b), 3, st.linear_velocity);
    std::copy_n(dBodyGetAngularVel(b), 3, st.angular_velocity);
  }
}

void Simulation::restore_bodies() {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const dBodyID b = bodies_[i].body;
    const BodyState& st = saved_bodies_[i];
    dBodySetPosition(b, st.position[0], st.position[1], st.position[2]);
    dBodySetQuaternion(b, st.quaternion);
    dBodySetLinearVel(b, st.linear_velocity[0], st.linear_velocity[1], st.linear_velocity[2]);
    dBodySetAngularVel(b, st.angular_velocity[0], st.angular_velocity[1], st.angular_velocity[2]);
  }
}

double Simulation::max_hinge_anchor_error_m() const {
  double e = 0.0;
  for (const HingeInfo& h : hinges_) {
    dVector3 a1, a2;
    dJointGetHingeAnchor(h.joint, a1);
    dJointGetHingeAnchor2(h.joint, a2);
    e = std::max(e, (vec(a1) - vec(a2)).norm());
  }
  return e;
}

double Simulation::motor_torque_nm(std::size_t hinge) const {
  // The hinge's rows act on the parent (body 1) as: a force at the anchor (the three ball rows),
  // torques perpendicular to the axis (two rows), and a torque along the axis (the motor and
  // the limit row, if any). The feedback holds their sum about the parent's centre of mass;
  // moving it to the anchor and projecting on the axis leaves the motor + limit torque.
  const dJointFeedback& fb = hinge_feedback_[hinge];
  const HingeInfo& h = hinges_[hinge];
  const Eigen::Vector3d t_anchor = vec(fb.t1) - h.lever_W_m.cross(vec(fb.f1));
  return t_anchor.dot(h.axis_W);
}

void Simulation::physics_step(double alpha) {
  // Servos: velocity motors tracking the interpolated command, torque limited by the URDF.
  // A motor row is unbounded unless its joint is at a limit (ODE then applies FMax as an
  // explicit torque, which must stay finite) or it was saturated in the last step.
  PartClock clock(setup_.profile_step_parts);
  const double gain = setup_.params.servo.position_gain_1_s;
  constexpr double kLimitMargin_rad = 1e-6;
  for (HingeInfo& h : hinges_) {
    const std::size_t a = static_cast<std::size_t>(h.actuated);
    const double q_prev = previous_command_.q_des_rad[a];
    const double q_cmd = command_.q_des_rad[a];
    const double q_target = q_prev + alpha * (q_cmd - q_prev);
    const double dq_ff = (q_cmd - q_prev) / kControlPeriod_s;
    const double q = dJointGetHingeAngle(h.joint);
    double vel = gain * (q_target - q) + dq_ff;
    vel = std::clamp(vel, -h.velocity_limit_rad_s, h.velocity_limit_rad_s);
    dJointSetHingeParam(h.joint, dParamVel, vel);
    if (!unbounded_servos_) continue;
    const bool at_limit = q <= h.lower_rad + kLimitMargin_rad || q >= h.upper_rad - kLimitMargin_rad;
    const bool bounded = h.keep_bounded || at_limit;
    if (bounded != h.bounded) {
      dJointSetHingeParam(h.joint, dParamFMax, bounded ? h.effort_nm : dInfinity);
      h.bounded = bounded;
    }
    dVector3 axis, anchor;
    dJointGetHingeAxis(h.joint, axis);
    dJointGetHingeAnchor(h.joint, anchor);
    h.axis_W = vec(axis);
    h.lever_W_m = vec(anchor) - vec(dBodyGetPosition(dJointGetBody(h.joint, 0)));
  }
  clock.lap(part_cost_.servos_s);
  feedback_used_ = 0;
  pending_contacts_.clear();
  dSpaceCollide2(reinterpret_cast<dGeomID>(robot_space_), reinterpret_cast<dGeomID>(env_space_), this,
                 &Simulation::near_callback);
  clock.lap(part_cost_.collision_s);
  create_contact_joints();
  clock.lap(part_cost_.contact_joints_s);
  if (unbounded_servos_ && !tree_) save_bodies();
  if (tree_ && push_active_) {
    dBodyAddForceAtPos(bodies_[0].body, push_force_.x(), push_force_.y(), push_force_.z(), push_point_.x(),
                       push_point_.y(), push_point_.z());
  }
  for (;;) {
    if (push_active_ && !tree_) {
      dBodyAddForceAtPos(bodies_[0].body, push_force_.x(), push_force_.y(), push_force_.z(), push_point_.x(),
                         push_point_.y(), push_point_.z());
    }
    t_solver_messages = &solver_messages_;
    if (tree_) {
      tree_->solve(setup_.params.physics_step_s, tree_contacts_);
    } else if (setup_.params.stepper == "quick_step") {
      dWorldQuickStep(world_, setup_.params.physics_step_s);
    } else {
      dWorldStep(world_, setup_.params.physics_step_s);
    }
    t_solver_messages = nullptr;
    // An unbounded motor that needed more than its effort: bound it and solve the step again
    // from the same state (and the same contacts). The bounded set only grows, so this ends;
    // the result is the solution with every motor bounded.
    bool again = false;
    for (std::size_t i = 0; unbounded_servos_ && i < hinges_.size(); ++i) {
      HingeInfo& h = hinges_[i];
      if (h.bounded || std::fabs(motor_torque_nm(i)) <= h.effort_nm) continue;
      dJointSetHingeParam(h.joint, dParamFMax, h.effort_nm);
      h.bounded = true;
      again = true;
    }
    if (!again) break;
    ++repeated_steps_;
    if (!tree_) restore_bodies();  // the tree stepper has not moved the bodies yet
  }
  if (tree_) tree_->integrate(setup_.params.physics_step_s);
  clock.lap(part_cost_.solver_s);
  // Keep a servo bounded while it stays near its limit torque, to avoid repeating steps.
  for (std::size_t i = 0; unbounded_servos_ && i < hinges_.size(); ++i) {
    HingeInfo& h = hinges_[i];
    h.keep_bounded = h.bounded && std::fabs(motor_torque_nm(i)) >= 0.95 * h.effort_nm;
  }
  // The ankle force sensors: the wrench the foot side transmits to the leg side through the
  // ankle hinge (constraint and motor rows together), as torque about the world origin.
  for (int f = 0; f < 2; ++f) {
    // With a compliant foot the sensor sits above the shock absorber and reads what it transmits.
    const dJointID through = bush_joint_[static_cast<std::size_t>(f)] ? bush_joint_[static_cast<std::size_t>(f)]
                                                                       : ankle_hinge_[static_cast<std::size_t>(f)];
    const dJointFeedback& fb = bush_joint_[static_cast<std::size_t>(f)]
                                   ? bush_feedback_[static_cast<std::size_t>(f)]
                                   : hinge_feedback_[static_cast<std::size_t>(ankle_hinge_index_[static_cast<std::size_t>(f)])];
    const Eigen::Vector3d force = vec(fb.f1);
    const Eigen::Vector3d c1 = vec(dBodyGetPosition(dJointGetBody(through, 0)));
    acc_ft_force_[static_cast<std::size_t>(f)] += force;
    acc_ft_torque_origin_[static_cast<std::size_t>(f)] += vec(fb.t1) + c1.cross(force);
  }
  // Contact forces the solver applied, per foot, as torque about the world origin.
  for (int k = 0; k < feedback_used_; ++k) {
    const int foot = feedback_foot_[static_cast<std::size_t>(k)];
    if (foot < 0) continue;
    const dJointFeedback& fb = feedback_[static_cast<std::size_t>(k)];
    const Eigen::Vector3d f = vec(fb.f1);
    const Eigen::Vector3d com = vec(dBodyGetPosition(bodies_[static_cast<std::size_t>(feedback_body_[static_cast<std::size_t>(k)])].body));
    acc_force_[static_cast<std::size_t>(foot)] += f;
    acc_torque_origin_[static_cast<std::size_t>(foot)] += vec(fb.t1) + com.cross(f);
  }
  if (setup_.profile_step_parts) {
    ++part_cost_.physics_steps;
    part_cost_.contact_points += static_cast<std::uint64_t>(feedback_used_);
  }
  dJointGroupEmpty(contact_group_);
  clock.lap(part_cost_.feedback_s);
}

const SensorFrame& Simulation::step(const JointCommand& command) {
  ensure_ode_ready();
  previous_command_ = command_;
  command_ = command;
  for (int f = 0; f < 2; ++f) {
    acc_force_[static_cast<std::size_t>(f)].setZero();
    acc_torque_origin_[static_cast<std::size_t>(f)].setZero();
    acc_ft_force_[static_cast<std::size_t>(f)].setZero();
    acc_ft_torque_origin_[static_cast<std::size_t>(f)].setZero();
  }
  for (int s = 1; s <= substeps_; ++s) physics_step(static_cast<double>(s) / substeps_);
  for (int f = 0; f < 2; ++f) {
    acc_force_[static_cast<std::size_t>(f)] /= substeps_;
    acc_torque_origin_[static_cast<std::size_t>(f)] /= substeps_;
    acc_ft_force_[static_cast<std::size_t>(f)] /= substeps_;
    acc_ft_torque_origin_[static_cast<std::size_t>(f)] /= substeps_;
  }
  ++tick_;
  PartClock clock(setup_.profile_step_parts);
  sample_sensors();
  sample_truth();
  clock.lap(part_cost_.sampling_s);
  return sensors_;
}

void Simulation::sample_sensors() {
  SensorFrame& s = sensors_;
  s.tick = tick_;
  s.time_s = time_s();
  for (int a = 0; a < kNumJoints; ++a) {
    const int h = hinge_of_actuated_[static_cast<std::size_t>(a)];
    if (h < 0) {
      s.q_rad[static_cast<std::size_t>(a)] = locked_q_[static_cast<std::size_t>(a)];
      s.dq_rad_s[static_cast<std::size_t>(a)] = 0.0;
    } else {
      s.q_rad[static_cast<std::size_t>(a)] = dJointGetHingeAngle(hinges_[static_cast<std::size_t>(h)].joint);
      s.dq_rad_s[static_cast<std::size_t>(a)] = dJointGetHingeAngleRate(hinges_[static_cast<std::size_t>(h)].joint);
    }
  }
  for (int f = 0; f < 2; ++f) {
    const Frame& fr = model_.frames[static_cast<std::size_t>(ft_frame_[static_cast<std::size_t>(f)])];
    const int bi = body_of_link_[static_cast<std::size_t>(fr.link)];
    const Eigen::Isometry3d X_WS = body_link_pose(bi) * X_body_link_fixed_[static_cast<std::size_t>(fr.link)] * fr.X_LF;
    const Eigen::Vector3d& F = acc_ft_force_[static_cast<std::size_t>(f)];
    const Eigen::Vector3d tau_s = acc_ft_torque_origin_[static_cast<std::size_t>(f)] - X_WS.translation().cross(F);
    const Eigen::Vector3d fs = X_WS.linear().transpose() * F;
    const Eigen::Vector3d ts = X_WS.linear().transpose() * tau_s;
    for (int i = 0; i < 3; ++i) {
      s.ankle_ft[static_cast<std::size_t>(f)].force_n[static_cast<std::size_t>(i)] = fs[i];
      s.ankle_ft[static_cast<std::size_t>(f)].torque_nm[static_cast<std::size_t>(i)] = ts[i];
    }
  }
  {
    const Frame& fr = model_.frames[static_cast<std::size_t>(imu_frame_)];
    const int bi = body_of_link_[static_cast<std::size_t>(fr.link)];
    const Eigen::Isometry3d X_WI = body_link_pose(bi) * X_body_link_fixed_[static_cast<std::size_t>(fr.link)] * fr.X_LF;
    const Eigen::Vector3d w = vec(dBodyGetAngularVel(bodies_[static_cast<std::size_t>(bi)].body));
    const Eigen::Vector3d v_end = imu_velocity_world();
    const Eigen::Vector3d a = tick_ == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d((v_end - imu_velocity_start_) / kControlPeriod_s);
    imu_velocity_start_ = v_end;
    const Eigen::Vector3d g(0, 0, -setup_.params.gravity_m_s2);
    const Eigen::Vector3d gyro = X_WI.linear().transpose() * w;
    const Eigen::Vector3d acc = X_WI.linear().transpose() * (a - g);
    for (int i = 0; i < 3; ++i) {
      s.imu.gyro_rad_s[static_cast<std::size_t>(i)] = gyro[i];
      s.imu.accel_m_s2[static_cast<std::size_t>(i)] = acc[i];
    }
  }
  if (setup_.params.sensor_noise) {
    const NoiseParams& n = setup_.params.noise;
    std::normal_distribution<double> unit(0.0, 1.0);
    for (int a = 0; a < kNumJoints; ++a) {
      if (hinge_of_actuated_[static_cast<std::size_t>(a)] < 0) continue;
      s.q_rad[static_cast<std::size_t>(a)] += n.encoder_rad * unit(rng_);
      s.dq_rad_s[static_cast<std::size_t>(a)] += n.encoder_velocity_rad_s * unit(rng_);
    }
    for (auto& w : s.ankle_ft) {
      for (double& v : w.force_n) v += n.force_n * unit(rng_);
      for (double& v : w.torque_nm) v += n.torque_nm * unit(rng_);
    }
    for (double& v : s.imu.gyro_rad_s) v += n.gyro_rad_s * unit(rng_);
    for (double& v : s.imu.accel_m_s2) v += n.accel_m_s2 * unit(rng_);
  }
}

void Simulation::sample_truth() {
  GroundTruth& t = truth_;
  t.tick = tick_;
  t.time_s = time_s();
  t.link_poses.resize(model_.links.size());
  for (std::size_t l = 0; l < model_.links.size(); ++l) {
    t.link_poses[l] = body_link_pose(body_of_link_[l]) * X_body_link_fixed_[l];
  }
  t.X_W_waist = t.link_poses[0];
  t.waist_angular_velocity_rad_s = vec(dBodyGetAngularVel(bodies_[0].body));
  {
    dVector3 v;
    const Eigen::Vector3d p = t.X_W_waist.translation();
    dBodyGetPointVel(bodies_[0].body, p.x(), p.y(), p.z(), v);
    t.waist_velocity_m_s = vec(v);
  }
  double mass = 0.0;
  Eigen::Vector3d mc = Eigen::Vector3d::Zero(), mv = Eigen::Vector3d::Zero();
  for (const BodyInfo& b : bodies_) {
    dMass dm;
    dBodyGetMass(b.body, &dm);
    mass += dm.mass;
    mc += dm.mass * vec(dBodyGetPosition(b.body));
    mv += dm.mass * vec(dBodyGetLinearVel(b.body));
  }
  t.com_m = mc / mass;
  t.com_velocity_m_s = mv / mass;
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), T = Eigen::Vector3d::Zero();
  for (int f = 0; f < 2; ++f) {
    t.contact_force_n[static_cast<std::size_t>(f)] = acc_force_[static_cast<std::size_t>(f)];
    t.contact_torque_origin_nm[static_cast<std::size_t>(f)] = acc_torque_origin_[static_cast<std::size_t>(f)];
    F += acc_force_[static_cast<std::size_t>(f)];
    T += acc_torque_origin_[static_cast<std::size_t>(f)];
    t.contact_count[static_cast<std::size_t>(f)] = 0;
    const Frame& sole = model_.frames[static_cast<std::size_t>(sole_frame_[static_cast<std::size_t>(f)])];
    // The true sole is the sole plate's, when the foot is compliant.
    const int pb = plate_body_[static_cast<std::size_t>(f)];
    t.X_W_sole[static_cast<std::size_t>(f)] =
        (pb >= 0 ? body_link_pose(pb) : t.link_poses[static_cast<std::size_t>(sole.link)]) * sole.X_LF;
  }
  for (int k = 0; k < feedback_used_; ++k) {
    const int foot = feedback_foot_[static_cast<std::size_t>(k)];
    if (foot < 0) continue;
    int& n = t.contact_count[static_cast<std::size_t>(foot)];
    if (n < kMaxTruthContacts) t.contact_points_m[static_cast<std::size_t>(foot)][static_cast<std::size_t>(n++)] = feedback_point_[static_cast<std::size_t>(k)];
  }
  if (F.z() > 1e-6) {
    t.zmp_m = Eigen::Vector2d(-T.y() / F.z(), T.x() / F.z());
  } else {
    t.zmp_m = Eigen::Vector2d(std::nan(""), std::nan(""));
  }
}

}  // namespace biped::sim
