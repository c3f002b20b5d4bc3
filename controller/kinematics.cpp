#include "controller/kinematics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>

#include "base/input_error.h"

namespace biped::controller {
namespace {

/// Joint angles within this much of a limit are not reported as beyond it (round-off of a
/// solution that sits exactly on a limit).
constexpr double kLimitSlackRad = 1e-9;

/// Floor of the Levenberg-Marquardt term, so that the normal equations stay solvable at an
/// exact singularity while not slowing the final Newton steps measurably.
constexpr double kMinDampingSquared = 1e-14;

template <typename T>
void check_range(const char* where, const char* field, T value, T lo, T hi, bool lo_open) {
  const bool ok = (lo_open ? value > lo : value >= lo) && value <= hi;
  if (!ok) {
    std::ostringstream os;
    os << where << "." << field << " = " << value << " is out of range (allowed " << (lo_open ? "(" : "[") << lo
       << ", " << hi << "])";
    throw InputError(os.str());
  }
}

/// Rotation by angle q (rad) about the unit axis a (Rodrigues' formula).
Eigen::Matrix3d axis_rotation(const Eigen::Vector3d& a, double q) {
  const double s = std::sin(q);
  const double c = std::cos(q);
  const double v = 1.0 - c;
  Eigen::Matrix3d R;
  R << c + a.x() * a.x() * v, a.x() * a.y() * v - a.z() * s, a.x() * a.z() * v + a.y() * s,  //
      a.y() * a.x() * v + a.z() * s, c + a.y() * a.y() * v, a.y() * a.z() * v - a.x() * s,  //
      a.z() * a.x() * v - a.y() * s, a.z() * a.y() * v + a.x() * s, c + a.z() * a.z() * v;
  return R;
}

/// Rotation vector (axis * angle, rad) of R, angle in [0, pi].
Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace

void LegIkOptions::validate() const {
  check_range("LegIkOptions", "max_iterations", max_iterations, 1, 1000, false);
  check_range("LegIkOptions", "position_tolerance_m", position_tolerance_m, 0.0, 1e-2, true);
  check_range("LegIkOptions", "rotation_tolerance_rad", rotation_tolerance_rad, 0.0, 1e-2, true);
  check_range("LegIkOptions", "damping", damping, 0.0, 1e3, false);
  check_range("LegIkOptions", "max_step_rad", max_step_rad, 0.0, 3.2, true);
}

void WaistForComOptions::validate() const {
  check_range("WaistForComOptions", "max_iterations", max_iterations, 1, 1000, false);
  check_range("WaistForComOptions", "com_tolerance_m", com_tolerance_m, 0.0, 1e-2, true);
  check_range("WaistForComOptions", "gain", gain, 0.0, 2.0, true);
  leg_ik.validate();
}

Kinematics::Kinematics(const RobotModel& model) {
  const std::string where = "Kinematics(model '" + model.name + "')";
  if (model.links.empty()) throw InputError(where + ": the model has no links");
  if (model.links[0].parent_joint != -1) throw InputError(where + ": link 0 '" + model.links[0].name + "' is not the root");
  for (double& l : lower_rad_) l = 0.0;
  for (double& u : upper_rad_) u = 0.0;

  links_.resize(model.links.size());
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const Link& l = model.links[i];
    LinkData& d = links_[i];
    d.name = l.name;
    d.mass_kg = l.mass_kg;
    d.com_m = l.com_m;
    total_mass_kg_ += l.mass_kg;
    if (i == 0) continue;
    if (l.parent_joint < 0 || l.parent_joint >= static_cast<int>(model.joints.size())) {
      throw InputError(where + ": link '" + l.name + "' has no parent joint");
    }
    const Joint& j = model.joints[static_cast<std::size_t>(l.parent_joint)];
    if (j.parent_link < 0 || j.parent_link >= static_cast<int>(i)) {
      throw InputError(where + ": link '" + l.name + "' comes before its parent (links must be ordered parents first)");
    }
    d.parent = j.parent_link;
    d.R_PJ = j.X_PJ.linear();
    d.p_PJ = j.X_PJ.translation();
    if (j.type == Joint::Type::kRevolute) {
      if (j.actuated_index < 0 || j.actuated_index >= kNumJoints) {
        throw InputError(where + ": revolute joint '" + j.name + "' is not one of the actuated joints");
      }
      d.actuated = j.actuated_index;
      d.axis = j.axis.normalized();
      lower_rad_[static_cast<std::size_t>(j.actuated_index)] = j.lower_rad;
      upper_rad_[static_cast<std::size_t>(j.actuated_index)] = j.upper_rad;
    }
  }
  for (int a = 0; a < kNumJoints; ++a) {
    int n = 0;
    for (const LinkData& d : links_) n += d.actuated == a ? 1 : 0;
    if (n != 1) {
      throw InputError(where + ": actuated joint '" + std::string(kJointNames[static_cast<std::size_t>(a)]) +
                       "' must drive exactly one link");
    }
  }

  frames_.resize(model.frames.size());
  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    const Frame& fr = model.frames[f];
    if (fr.link < 0 || fr.link >= num_links()) throw InputError(where + ": frame '" + fr.name + "' has no link");
    frames_[f] = FrameData{fr.name, fr.link, fr.X_LF};
  }
  auto need_frame = [&](const char* name) {
    const int f = frame_index(name);
    if (f < 0) throw InputError(where + ": required frame '" + std::string(name) + "' is missing");
    return f;
  };
  imu_frame_ = need_frame(FrameNames::kImu);

  for (int foot = 0; foot < 2; ++foot) {
    LegData& leg = legs_[static_cast<std::size_t>(foot)];
    leg.sole_frame = need_frame(foot == kRight ? FrameNames::kRightSole : FrameNames::kLeftSole);
    leg.ankle_ft_frame = need_frame(foot == kRight ? FrameNames::kRightAnkleFt : FrameNames::kLeftAnkleFt);
    leg.first_joint = foot == kRight ? JointIndex::kRightLeg : JointIndex::kLeftLeg;
    // Chain from the sole's link up to the waist, then reversed to run root side first.
    std::array<int, kMaxLegChain> up{};
    int n = 0;
    for (int l = frames_[static_cast<std::size_t>(leg.sole_frame)].link; l != 0; l = links_[static_cast<std::size_t>(l)].parent) {
      if (n == kMaxLegChain) {
        throw InputError(where + ": the chain from the waist to frame '" + frame_name(leg.sole_frame) + "' is longer than " +
                         std::to_string(kMaxLegChain) + " joints");
      }
      up[static_cast<std::size_t>(n++)] = l;
    }
    leg.chain_length = n;
    int slot = 0;
    for (int k = 0; k < n; ++k) {
      const int l = up[static_cast<std::size_t>(n - 1 - k)];
      leg.chain[static_cast<std::size_t>(k)] = l;
      const int a = links_[static_cast<std::size_t>(l)].actuated;
      if (a < 0) {
        leg.leg_slot[static_cast<std::size_t>(k)] = -1;
        continue;
      }
      if (slot >= JointIndex::kLegJoints || a != leg.first_joint + slot) {
        throw InputError(where + ": the chain from the waist to frame '" + frame_name(leg.sole_frame) + "' has joint '" +
                         std::string(kJointNames[static_cast<std::size_t>(a)]) + "' where '" +
                         (slot < JointIndex::kLegJoints
                              ? std::string(kJointNames[static_cast<std::size_t>(leg.first_joint + slot)])
                              : std::string("no further revolute joint")) +
                         "' was expected");
      }
      leg.leg_slot[static_cast<std::size_t>(k)] = slot++;
      if (slot == JointIndex::kLegJoints) leg.ankle_link = l;
    }
    if (slot != JointIndex::kLegJoints) {
      throw InputError(where + ": the chain from the waist to frame '" + frame_name(leg.sole_frame) + "' has " +
                       std::to_string(slot) + " revolute joints (expected 6)");
    }
    // Constant parts: hip origin in the waist, sole in the ankle link, reach bound.
    std::array<Eigen::Isometry3d, kMaxLegChain> X_BL;
    const LegAngles zero{};
    leg_chain(leg, zero, X_BL.data());
    bool after_ankle = false;
    bool after_hip = false;
    for (int k = 0; k < n; ++k) {
      const int l = leg.chain[static_cast<std::size_t>(k)];
      const int s = leg.leg_slot[static_cast<std::size_t>(k)];
      if (after_hip && !after_ankle) leg.reach_m += links_[static_cast<std::size_t>(l)].p_PJ.norm();
      if (s == 0) {
        leg.p_B_hip = X_BL[static_cast<std::size_t>(k)].translation();
        after_hip = true;
      }
      if (s == JointIndex::kLegJoints - 1) after_ankle = true;
    }
    const Eigen::Isometry3d X_BA = X_BL[static_cast<std::size_t>(
        std::find(leg.chain.begin(), leg.chain.begin() + n, leg.ankle_link) - leg.chain.begin())];
    const Eigen::Isometry3d X_BS = X_BL[static_cast<std::size_t>(n - 1)] * frames_[static_cast<std::size_t>(leg.sole_frame)].X_LF;
    leg.X_AS = X_BA.inverse() * X_BS;
    derive_analytic_leg(leg);
  }

  // The legs' mass lumped onto their chain links; the links outside the legs are the upper body.
  std::vector<int> leg_of_link(links_.size(), -1);
  std::vector<int> chain_index(links_.size(), -1);
  for (int foot = 0; foot < 2; ++foot) {
    const LegData& leg = legs_[static_cast<std::size_t>(foot)];
    leg_of_link[static_cast<std::size_t>(leg.chain[0])] = foot;
    for (int k = 0; k < leg.chain_length; ++k) chain_index[static_cast<std::size_t>(leg.chain[static_cast<std::size_t>(k)])] = k;
  }
  for (std::size_t i = 1; i < links_.size(); ++i) {
    if (leg_of_link[i] < 0) leg_of_link[i] = leg_of_link[static_cast<std::size_t>(links_[i].parent)];
    if (leg_of_link[i] < 0) {
      upper_links_.push_back(static_cast<int>(i));
      continue;
    }
    LegData& leg = legs_[static_cast<std::size_t>(leg_of_link[i])];
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();  // link i in the chain link it hangs from
    int l = static_cast<int>(i);
    // A link behind a joint off the chain is lumped at that joint's zero angle: then only the
    // waist step's Jacobian uses the lumped masses, and the COM comes from forward().
    while (chain_index[static_cast<std::size_t>(l)] < 0) {
      if (links_[static_cast<std::size_t>(l)].actuated >= 0) legs_lumped_ = false;
      X = joint_transform(l, 0.0) * X;
      l = links_[static_cast<std::size_t>(l)].parent;
    }
    const std::size_t k = static_cast<std::size_t>(chain_index[static_cast<std::size_t>(l)]);
    leg.chain_mass_kg[k] += links_[i].mass_kg;
    leg.chain_moment[k] += links_[i].mass_kg * (X * links_[i].com_m);
  }
}

void Kinematics::derive_analytic_leg(LegData& leg) const {
  // Tolerances of the structure test: unit axes and points (m) at the zero pose.
  constexpr double kAxisTol = 1e-12;
  constexpr double kPointTol = 1e-12;
  LegData::Analytic g;
  std::array<Eigen::Isometry3d, kMaxLegChain> X_BL;
  leg_chain(leg, LegAngles{}, X_BL.data());
  std::array<Eigen::Vector3d, 6> axis;
  std::array<Eigen::Vector3d, 6> point;
  for (int k = 0; k < leg.chain_length; ++k) {
    const int s = leg.leg_slot[static_cast<std::size_t>(k)];
    if (s < 0) continue;
    const Eigen::Isometry3d& X = X_BL[static_cast<std::size_t>(k)];
    axis[static_cast<std::size_t>(s)] = X.linear() * links_[static_cast<std::size_t>(leg.chain[static_cast<std::size_t>(k)])].axis;
    point[static_cast<std::size_t>(s)] = X.translation();
  }
  // Waist axis of each joint: hip yaw z, hip roll x, hip pitch y, knee y, ankle pitch y, ankle roll x.
  constexpr int kWaistAxis[6] = {2, 0, 1, 1, 1, 0};
  for (std::size_t i = 0; i < 6; ++i) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(kWaistAxis[i]);
    const double d = axis[i].dot(e);
    if ((axis[i] - (d > 0 ? 1.0 : -1.0) * e).norm() > kAxisTol) return;
    g.sign[i] = d > 0 ? 1.0 : -1.0;
  }
  // Roll (an x line) and pitch (a y line) axes meet when their points share z.
  if (std::abs(point[1].z() - point[2].z()) > kPointTol || std::abs(point[4].z() - point[5].z()) > kPointTol) return;
  g.hip = Eigen::Vector3d(point[2].x(), point[1].y(), point[1].z());
  const Eigen::Vector3d ankle(point[4].x(), point[5].y(), point[5].z());
  // Hip, knee axis and ankle in one x-z plane, the knee on the segment from the hip down to the ankle.
  if (std::abs(ankle.y() - g.hip.y()) > kPointTol) return;
  const Eigen::Vector2d hip_xz(g.hip.x(), g.hip.z());
  const Eigen::Vector2d u = Eigen::Vector2d(point[3].x(), point[3].z()) - hip_xz;
  const Eigen::Vector2d w = Eigen::Vector2d(ankle.x(), ankle.z()) - Eigen::Vector2d(point[3].x(), point[3].z());
  g.thigh_m = u.norm();
  g.shank_m = w.norm();
  if (g.thigh_m < 1e-6 || g.shank_m < 1e-6) return;
  if (std::abs(u.x() * w.y() - u.y() * w.x()) > kPointTol * (g.thigh_m + g.shank_m) || u.dot(w) <= 0.0) return;
  g.down = (u + w).normalized();
  if (g.down.y() >= 0.0) return;  // the ankle below the hip
  g.yaw_point = point[0];
  const Eigen::Isometry3d X_BS0 = X_BL[static_cast<std::size_t>(leg.chain_length - 1)] * frames_[static_cast<std::size_t>(leg.sole_frame)].X_LF;
  g.R_BS0 = X_BS0.linear();
  g.ankle_in_sole = X_BS0.inverse() * ankle;
  g.valid = true;
  leg.analytic = g;
}

KinematicsState Kinematics::make_state() const {
  KinematicsState s;
  s.X_WL.assign(links_.size(), Eigen::Isometry3d::Identity());
  s.X_WF.assign(frames_.size(), Eigen::Isometry3d::Identity());
  s.mass_kg = total_mass_kg_;
  return s;
}

int Kinematics::link_index(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int Kinematics::frame_index(const std::string& name) const {
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    if (frames_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Eigen::Isometry3d Kinematics::joint_transform(int link, double q) const {
  const LinkData& d = links_[static_cast<std::size_t>(link)];
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = d.p_PJ;
  X.linear() = d.actuated >= 0 ? Eigen::Matrix3d(d.R_PJ * axis_rotation(d.axis, q)) : d.R_PJ;
  return X;
}

void Kinematics::forward(const Eigen::Isometry3d& X_WB, const JointAngles& q, KinematicsState& state) const {
  state.X_WB = X_WB;
  state.q = q;
  state.X_WL[0] = X_WB;
  Eigen::Vector3d mc = links_[0].mass_kg * (X_WB * links_[0].com_m);
  for (std::size_t i = 1; i < links_.size(); ++i) {
    const LinkData& d = links_[i];
    const double qi = d.actuated >= 0 ? q[static_cast<std::size_t>(d.actuated)] : 0.0;
    state.X_WL[i] = state.X_WL[static_cast<std::size_t>(d.parent)] * joint_transform(static_cast<int>(i), qi);
    mc += d.mass_kg * (state.X_WL[i] * d.com_m);
  }
  for (std::size_t f = 0; f < frames_.size(); ++f) {
    state.X_WF[f] = state.X_WL[static_cast<std::size_t>(frames_[f].link)] * frames_[f].X_LF;
  }
  state.mass_kg = total_mass_kg_;
  state.com_W = mc / total_mass_kg_;
}

Eigen::Isometry3d Kinematics::frame_in_waist(int frame, const JointAngles& q) const {
  const FrameData& fr = frames_[static_cast<std::size_t>(frame)];
  Eigen::Isometry3d X = fr.X_LF;
  for (int l = fr.link; l != 0; l = links_[static_cast<std::size_t>(l)].parent) {
    const int a = links_[static_cast<std::size_t>(l)].actuated;
    X = joint_transform(l, a >= 0 ? q[static_cast<std::size_t>(a)] : 0.0) * X;
  }
  return X;
}

void Kinematics::leg_chain(const LegData& leg, const LegAngles& q_leg, Eigen::Isometry3d* X_BL) const {
  // The chain starts at a child of the waist (checked in the constructor: it ends at link 0).
  for (int k = 0; k < leg.chain_length; ++k) {
    const int l = leg.chain[static_cast<std::size_t>(k)];
    const int s = leg.leg_slot[static_cast<std::size_t>(k)];
    const Eigen::Isometry3d X_PL = joint_transform(l, s >= 0 ? q_leg[static_cast<std::size_t>(s)] : 0.0);
    X_BL[k] = k == 0 ? X_PL : X_BL[k - 1] * X_PL;
  }
}

Eigen::Isometry3d Kinematics::sole_in_waist(int foot, const LegAngles& q_leg) const {
  const LegData& leg = legs_[static_cast<std::size_t>(foot)];
  std::array<Eigen::Isometry3d, kMaxLegChain> X_BL;
  leg_chain(leg, q_leg, X_BL.data());
  return X_BL[static_cast<std::size_t>(leg.chain_length - 1)] * frames_[static_cast<std::size_t>(leg.sole_frame)].X_LF;
}

Eigen::Isometry3d Kinematics::ankle_ft_in_waist(int foot, const LegAngles& q_leg) const {
  const LegData& leg = legs_[static_cast<std::size_t>(foot)];
  JointAngles q{};
  set_leg(foot, q_leg, q);
  // The sensor frame may hang off any link of the leg: walk its own chain.
  return frame_in_waist(leg.ankle_ft_frame, q);
}

LegJacobian Kinematics::leg_jacobian_in_waist(int foot, const LegAngles& q_leg, Eigen::Isometry3d* X_BS_out) const {
  const LegData& leg = legs_[static_cast<std::size_t>(foot)];
  std::array<Eigen::Isometry3d, kMaxLegChain> X_BL;
  leg_chain(leg, q_leg, X_BL.data());
  const Eigen::Isometry3d X_BS =
      X_BL[static_cast<std::size_t>(leg.chain_length - 1)] * frames_[static_cast<std::size_t>(leg.sole_frame)].X_LF;
  if (X_BS_out != nullptr) *X_BS_out = X_BS;
  return leg_jacobian_of_chain(leg, X_BL.data(), X_BS);
}

LegJacobian Kinematics::leg_jacobian_of_chain(const LegData& leg, const Eigen::Isometry3d* X_BL,
                                              const Eigen::Isometry3d& X_BS) const {
  LegJacobian J = LegJacobian::Zero();
  for (int k = 0; k < leg.chain_length; ++k) {
    const int s = leg.leg_slot[static_cast<std::size_t>(k)];
    if (s < 0) continue;
    const Eigen::Isometry3d& X = X_BL[static_cast<std::size_t>(k)];
    // The joint frame is the child link frame, so the axis and origin come from X_BL[k].
    const Eigen::Vector3d w = X.linear() * links_[static_cast<std::size_t>(leg.chain[static_cast<std::size_t>(k)])].axis;
    J.block<3, 1>(0, s) = w.cross(X_BS.translation() - X.translation());
    J.block<3, 1>(3, s) = w;
  }
  return J;
}

LegJacobian Kinematics::leg_jacobian(int foot, const Eigen::Isometry3d& X_WB, const LegAngles& q_leg) const {
  LegJacobian J = leg_jacobian_in_waist(foot, q_leg);
  const Eigen::Matrix3d R = X_WB.linear();
  J.topRows<3>() = (R * J.topRows<3>()).eval();
  J.bottomRows<3>() = (R * J.bottomRows<3>()).eval();
  return J;
}

double Kinematics::leg_extension(int foot, const Eigen::Isometry3d& X_WB, const Eigen::Isometry3d& X_WS) const {
  const LegData& leg = legs_[static_cast<std::size_t>(foot)];
  const Eigen::Vector3d p_B_ankle = (X_WB.inverse() * X_WS * leg.X_AS.inverse()).translation();
  return (p_B_ankle - leg.p_B_hip).norm() / leg.reach_m;
}

double Kinematics::analytic_leg_pass(const LegData::Analytic& g, double t0, const Eigen::Matrix3d& R_des,
                                     const Eigen::Vector3d& p_ankle, double knee_branch, std::array<double, 6>& t,
                                     bool& in_reach) const {
  // The hip point for the guessed yaw, seen from the ankle in the target's frame: r.
  const double c0 = std::cos(t0);
  const double s0 = std::sin(t0);
  const Eigen::Vector3d hy = g.hip - g.yaw_point;
  const Eigen::Vector3d p_hip = g.yaw_point + Eigen::Vector3d(c0 * hy.x() - s0 * hy.y(), s0 * hy.x() + c0 * hy.y(), hy.z());
  const Eigen::Vector3d r = R_des.transpose() * (p_hip - p_ankle);
  // Ankle roll brings r into the pitch plane: Rx(t5) r = (r_x, 0, rho), the branch |t5| <= pi/2
  // (rho < 0 when the hip is below the ankle in the sole's frame).
  const double side = r.z() >= 0.0 ? 1.0 : -1.0;
  const double rho_abs = std::sqrt(r.y() * r.y() + r.z() * r.z());
  const double rho = side * rho_abs;
  t[5] = std::atan2(side * r.y(), side * r.z());
  const double c5 = rho_abs > 0.0 ? side * r.z() / rho_abs : 1.0;
  const double s5 = rho_abs > 0.0 ? side * r.y() / rho_abs : 0.0;
  // Knee from the hip-ankle distance (law of cosines); a target out of reach straightens (folds) it.
  const double a = g.thigh_m;
  const double b = g.shank_m;
  const double ck_raw = (r.squaredNorm() - a * a - b * b) / (2.0 * a * b);
  in_reach = std::abs(ck_raw) <= 1.0;
  const double ck = std::clamp(ck_raw, -1.0, 1.0);
  const double sk = knee_branch * std::sqrt(1.0 - ck * ck);
  t[3] = knee_branch * std::acos(ck);
  // Ankle pitch: t3 + t4 = beta turns the bent leg's hip-to-ankle direction onto -(r_x, rho) in
  // the x-z plane (angles there measured as atan2(x, z), the sense Ry adds to). beta is the angle
  // from -(r_x, rho) to the straight leg's direction plus the knee's bend of that direction,
  // composed as unit complex numbers (cos + i sin).
  const double dx = g.down.x();
  const double dz = g.down.y();
  const double cross = -dx * rho + dz * r.x();
  const double dot = -r.x() * dx - rho * dz;
  const double bend_c = a + b * ck;
  const double bend_s = b * sk;
  const double n = std::sqrt((cross * cross + dot * dot) * (bend_c * bend_c + bend_s * bend_s));
  const double cb = n > 0.0 ? (dot * bend_c - cross * bend_s) / n : 1.0;
  const double sb = n > 0.0 ? (dot * bend_s + cross * bend_c) / n : 0.0;
  t[4] = std::atan2(sb, cb) - t[3];
  // Hip: Rz(t0) Rx(t1) Ry(t2) = M = R_des Rx(-t5) Ry(-beta), the branch cos t1 >= 0.
  Eigen::Matrix3d R_ankle;
  R_ankle << cb, 0.0, -sb,       //
      s5 * sb, c5, s5 * cb,      //
      c5 * sb, -s5, c5 * cb;
  const Eigen::Matrix3d M = R_des * R_ankle;
  t[0] = std::atan2(-M(0, 1), M(1, 1));
  t[1] = std::atan2(M(2, 1), std::sqrt(M(0, 1) * M(0, 1) + M(1, 1) * M(1, 1)));
  t[2] = std::atan2(-M(2, 0), M(2, 2));
  return t[0];
}

LegAngles Kinematics::analytic_leg_ik(int foot, const Eigen::Isometry3d& X_BS_target, const LegAngles& q_init,
                                      bool* in_reach) const {
  const LegData& leg = legs_[static_cast<std::size_t>(foot)];
  const LegData::Analytic& g = leg.analytic;
  assert(g.valid);
  const Eigen::Matrix3d R_des = X_BS_target.linear() * g.R_BS0.transpose();
  const Eigen::Vector3d p_ankle = X_BS_target * g.ankle_in_sole;
  // The knee's branch: the sign its limits allow, else the sign of the initial guess.
  const std::size_t knee = static_cast<std::size_t>(leg.first_joint + 3);
  const double t_lo = g.sign[3] > 0 ? lower_rad_[knee] : -upper_rad_[knee];
  const double t_hi = g.sign[3] > 0 ? upper_rad_[knee] : -lower_rad_[knee];
  const double branch = t_lo >= 0.0 ? 1.0 : (t_hi <= 0.0 ? -1.0 : (g.sign[3] * q_init[3] >= 0.0 ? 1.0 : -1.0));
  // The hip yaw moves the hip point (the yaw axis may be offset from it), so the closed form is a
  // function t0 -> F(t0) whose fixed point is the solution: secant iterations on F(t0) - t0, each
  // contracting by about the offset over the leg's length.
  constexpr double kYawTolerance = 1e-14;
  constexpr int kMaxYawPasses = 12;
  std::array<double, 6> t{};
  bool reach = true;
  double y0 = g.sign[0] * q_init[0];
  if (!std::isfinite(y0)) y0 = 0.0;
  double f0 = analytic_leg_pass(g, y0, R_des, p_ankle, branch, t, reach) - y0;
  double y1 = y0 + f0;
  for (int pass = 1; pass < kMaxYawPasses && std::abs(f0) > kYawTolerance; ++pass) {
    const double f1 = analytic_leg_pass(g, y1, R_des, p_ankle, branch, t, reach) - y1;
    if (!(std::abs(f1) > kYawTolerance)) break;
    const double df = f1 - f0;
    const double y2 = std::abs(df) > 1e-300 ? y1 - f1 * (y1 - y0) / df : y1 + f1;
    y0 = y1;
    f0 = f1;
    y1 = y2;
  }
  LegAngles q{};
  for (std::size_t i = 0; i < 6; ++i) q[i] = g.sign[i] * t[i];
  if (in_reach != nullptr) *in_reach = reach;
  return q;
}

LegIkStatus Kinematics::solve_leg_ik(int foot, const Eigen::Isometry3d& X_WB, const Eigen::Isometry3d& X_WS_target,
                                     const LegAngles& q_init, LegAngles& q_out, const LegIkOptions& options) const {
  std::array<Eigen::Isometry3d, kMaxLegChain> X_BL;
  return solve_leg_in_waist(foot, X_WB.inverse() * X_WS_target, q_init, q_out, options, X_BL.data());
}

LegIkStatus Kinematics::solve_leg_in_waist(int foot, const Eigen::Isometry3d& X_BT, const LegAngles& q_init,
                                           LegAngles& q_out, const LegIkOptions& options, Eigen::Isometry3d* X_BL) const {
  const LegData& leg = legs_[static_cast<std::size_t>(foot)];
  LegIkStatus st;
  const Eigen::Vector3d p_B_ankle = (X_BT * leg.X_AS.inverse()).translation();
  st.unreachable = (p_B_ankle - leg.p_B_hip).norm() > leg.reach_m * (1.0 + 1e-9);

  Eigen::Matrix<double, 6, 1> q;
  for (int i = 0; i < 6; ++i) q(i) = q_init[static_cast<std::size_t>(i)];
  std::uint8_t held = 0;  // clamp_to_limits: joints the last step (or the start) pushed beyond a limit
  if (options.analytic_start && leg.analytic.valid) {
    bool in_reach = false;
    const LegAngles q0 = analytic_leg_ik(foot, X_BT, q_init, &in_reach);
    if (in_reach && std::all_of(q0.begin(), q0.end(), [](double v) { return std::isfinite(v); })) {
      for (int i = 0; i < 6; ++i) q(i) = q0[static_cast<std::size_t>(i)];
      if (options.clamp_to_limits) {
        for (int i = 0; i < 6; ++i) {
          const std::size_t a = static_cast<std::size_t>(leg.first_joint + i);
          const double c = std::clamp(q(i), lower_rad_[a], upper_rad_[a]);
          if (c != q(i)) held = static_cast<std::uint8_t>(held | (1u << i));
          q(i) = c;
        }
      }
    }
  }
  LegAngles qa{};
  for (int it = 0;; ++it) {
    for (int i = 0; i < 6; ++i) qa[static_cast<std::size_t>(i)] = q(i);
    leg_chain(leg, qa, X_BL);
    const Eigen::Isometry3d X_BS =
        X_BL[static_cast<std::size_t>(leg.chain_length - 1)] * frames_[static_cast<std::size_t>(leg.sole_frame)].X_LF;
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = X_BT.translation() - X_BS.translation();
    e.tail<3>() = rotation_log(X_BT.linear() * X_BS.linear().transpose());
    st.position_residual_m = e.head<3>().norm();
    st.rotation_residual_rad = e.tail<3>().norm();
    st.iterations = it;
    if (st.position_residual_m < options.position_tolerance_m && st.rotation_residual_rad < options.rotation_tolerance_rad) {
      st.converged = true;
      break;
    }
    if (it >= options.max_iterations) break;
    const LegJacobian J = leg_jacobian_of_chain(leg, X_BL, X_BS);
    // Levenberg-Marquardt step dq = J^T (J J^T + lambda^2 I)^-1 e.
    const double lambda2 = options.damping * e.squaredNorm() + kMinDampingSquared;
    const LegJacobian A = J * J.transpose() + lambda2 * LegJacobian::Identity();
    Eigen::Matrix<double, 6, 1> dq = J.transpose() * A.ldlt().solve(e);
    const double m = dq.cwiseAbs().maxCoeff();
    if (!(m <= options.max_step_rad)) {
      if (!std::isfinite(m)) break;
      dq *= options.max_step_rad / m;
    }
    q += dq;
    if (options.clamp_to_limits) {
      held = 0;
      for (int i = 0; i < 6; ++i) {
        const std::size_t a = static_cast<std::size_t>(leg.first_joint + i);
        const double c = std::clamp(q(i), lower_rad_[a], upper_rad_[a]);
        if (c != q(i)) held = static_cast<std::uint8_t>(held | (1u << i));
        q(i) = c;
      }
    }
  }
  q_out = qa;
  st.limit_mask = options.clamp_to_limits ? held : leg_limit_mask(foot, q_out);
  st.limit_hit = st.limit_mask != 0;
  for (int i = 0; i < 6; ++i) {
    if (st.limit_mask & (1u << i)) {
      st.limit_joint = leg.first_joint + i;
      break;
    }
  }
  return st;
}

LegIkStatus Kinematics::solve_leg_ik(int foot, const Eigen::Isometry3d& X_WB, const Eigen::Isometry3d& X_WS_target,
                                     JointAngles& q, const LegIkOptions& options) const {
  LegAngles q_leg = leg_of(foot, q);
  const LegIkStatus st = solve_leg_ik(foot, X_WB, X_WS_target, q_leg, q_leg, options);
  set_leg(foot, q_leg, q);
  return st;
}

Eigen::Vector3d Kinematics::leg_moment(const LegData& leg, const Eigen::Isometry3d* X_BL) const {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (int k = 0; k < leg.chain_length; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    m += leg.chain_mass_kg[kk] * X_BL[k].translation() + X_BL[k].linear() * leg.chain_moment[kk];
  }
  return m;
}

Eigen::Matrix3d Kinematics::leg_moment_jacobian(const LegData& leg, const Eigen::Isometry3d* X_BL) const {
  // d(moment)/dq: joint j turns the links from its own on, so its column is
  // axis_j x (moment of those links - their mass * origin_j) (suffix sums down the chain).
  Eigen::Matrix<double, 3, 6> J_mq = Eigen::Matrix<double, 3, 6>::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (int k = leg.chain_length - 1; k >= 0; --k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    moment += leg.chain_mass_kg[kk] * X_BL[k].translation() + X_BL[k].linear() * leg.chain_moment[kk];
    mass += leg.chain_mass_kg[kk];
    const int s = leg.leg_slot[kk];
    if (s < 0) continue;
    const Eigen::Vector3d w = X_BL[k].linear() * links_[static_cast<std::size_t>(leg.chain[kk])].axis;
    J_mq.col(s) = w.cross(moment - mass * X_BL[k].translation());
  }
  // Moving the waist by dp (waist axes) with the sole held moves the sole by -dp in the waist
  // frame: dq = J_leg^-1 [-dp; 0].
  const Eigen::Isometry3d X_BS =
      X_BL[leg.chain_length - 1] * frames_[static_cast<std::size_t>(leg.sole_frame)].X_LF;
  const LegJacobian J_leg = leg_jacobian_of_chain(leg, X_BL, X_BS);
  Eigen::Matrix<double, 6, 3> rhs = Eigen::Matrix<double, 6, 3>::Zero();
  rhs.topRows<3>() = -Eigen::Matrix3d::Identity();
  const Eigen::Matrix<double, 6, 3> dq_dp = J_leg.partialPivLu().solve(rhs);
  return J_mq * dq_dp;
}

const Eigen::Vector3d& Kinematics::upper_moment(const JointAngles& q, KinematicsState& state) const {
  bool same = state.upper_valid;
  for (int a = 0; a < kNumJoints && same; ++a) {
    const bool leg = (a >= JointIndex::kRightLeg && a < JointIndex::kRightLeg + JointIndex::kLegJoints) ||
                     (a >= JointIndex::kLeftLeg && a < JointIndex::kLeftLeg + JointIndex::kLegJoints);
    same = leg || q[static_cast<std::size_t>(a)] == state.upper_q[static_cast<std::size_t>(a)];
  }
  if (same) return state.upper_moment_B;
  state.X_WL[0] = Eigen::Isometry3d::Identity();
  Eigen::Vector3d m = links_[0].mass_kg * links_[0].com_m;
  for (const int i : upper_links_) {
    const LinkData& d = links_[static_cast<std::size_t>(i)];
    const double qi = d.actuated >= 0 ? q[static_cast<std::size_t>(d.actuated)] : 0.0;
    const Eigen::Isometry3d& X = state.X_WL[static_cast<std::size_t>(i)] =
        state.X_WL[static_cast<std::size_t>(d.parent)] * joint_transform(i, qi);
    m += d.mass_kg * (X * d.com_m);
  }
  state.upper_valid = true;
  state.upper_q = q;
  state.upper_moment_B = m;
  return state.upper_moment_B;
}

WaistForComResult Kinematics::solve_waist_for_com(const Eigen::Vector3d& com_des_W, const Eigen::Matrix3d& R_WB,
                                                  const Eigen::Isometry3d& X_WS_right, const Eigen::Isometry3d& X_WS_left,
                                                  const Eigen::Vector3d& waist_position_guess_W, JointAngles& q,
                                                  KinematicsState& state, const WaistForComOptions& options) const {
  WaistForComResult r;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = R_WB;
  X_WB.translation() = waist_position_guess_W;
  const Eigen::Vector3d upper = legs_lumped_ ? upper_moment(q, state) : Eigen::Vector3d::Zero();
  std::array<std::array<Eigen::Isometry3d, kMaxLegChain>, 2> X_BL;
  Eigen::Matrix3d step = Eigen::Matrix3d::Identity();  // J^-1
  bool have_step = !options.com_jacobian;
  const std::array<const Eigen::Isometry3d*, 2> X_WS = {&X_WS_right, &X_WS_left};
  for (;;) {
    const Eigen::Isometry3d X_BW = X_WB.inverse();
    for (int foot = 0; foot < 2; ++foot) {
      const std::size_t f = static_cast<std::size_t>(foot);
      LegAngles q_leg = leg_of(foot, q);
      r.leg[f] = solve_leg_in_waist(foot, X_BW * *X_WS[f], q_leg, q_leg, options.leg_ik, X_BL[f].data());
      set_leg(foot, q_leg, q);
    }
    if (legs_lumped_) {
      r.com_W = X_WB.translation() +
                R_WB * ((upper + leg_moment(legs_[kRight], X_BL[kRight].data()) + leg_moment(legs_[kLeft], X_BL[kLeft].data())) /
                        total_mass_kg_);
    } else {
      forward(X_WB, q, state);
      r.com_W = state.com_W;
    }
    const Eigen::Vector3d err = com_des_W - r.com_W;
    r.com_residual_m = err.norm();
    if (r.com_residual_m < options.com_tolerance_m || r.iterations >= options.max_iterations ||
        !std::isfinite(r.com_residual_m)) {
      break;
    }
    if (!have_step) {
      // The COM's Jacobian with respect to the waist position (world), the soles held.
      have_step = true;
      const Eigen::Matrix3d dL = leg_moment_jacobian(legs_[kRight], X_BL[kRight].data()) +
                                 leg_moment_jacobian(legs_[kLeft], X_BL[kLeft].data());
      const Eigen::Matrix3d J = Eigen::Matrix3d::Identity() + R_WB * dL * R_WB.transpose() / total_mass_kg_;
      const Eigen::Matrix3d J_inv = J.inverse();
      // A leg at its singularity gives no usable Jacobian: plain fixed-point steps then.
      if (J_inv.allFinite() && (J_inv - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 10.0) step = J_inv;
    }
    X_WB.translation() += options.gain * (step * err);
    ++r.iterations;
  }
  if (options.forward_state && legs_lumped_) {
    forward(X_WB, q, state);
    r.com_W = state.com_W;
    r.com_residual_m = (com_des_W - r.com_W).norm();
  }
  r.waist_position_W = X_WB.translation();
  r.converged = r.com_residual_m < options.com_tolerance_m && r.leg[kRight].converged && r.leg[kLeft].converged;
  return r;
}

std::uint8_t Kinematics::leg_limit_mask(int foot, const LegAngles& q_leg) const {
  const int first = legs_[static_cast<std::size_t>(foot)].first_joint;
  std::uint8_t mask = 0;
  for (int i = 0; i < 6; ++i) {
    const std::size_t a = static_cast<std::size_t>(first + i);
    const double v = q_leg[static_cast<std::size_t>(i)];
    // Written so that NaN counts as outside.
    if (!(v >= lower_rad_[a] - kLimitSlackRad && v <= upper_rad_[a] + kLimitSlackRad)) {
      mask = static_cast<std::uint8_t>(mask | (1u << i));
    }
  }
  return mask;
}

std::uint8_t Kinematics::clamp_leg(int foot, LegAngles& q_leg) const {
  const int first = legs_[static_cast<std::size_t>(foot)].first_joint;
  std::uint8_t mask = 0;
  for (int i = 0; i < 6; ++i) {
    const std::size_t a = static_cast<std::size_t>(first + i);
    double& v = q_leg[static_cast<std::size_t>(i)];
    const double c = std::clamp(v, lower_rad_[a], upper_rad_[a]);
    if (c != v) {
      v = c;
      mask = static_cast<std::uint8_t>(mask | (1u << i));
    }
  }
  return mask;
}

int Kinematics::clamp_all(JointAngles& q) const {
  int n = 0;
  for (std::size_t a = 0; a < q.size(); ++a) {
    const double c = std::clamp(q[a], lower_rad_[a], upper_rad_[a]);
    if (c != q[a]) {
      q[a] = c;
      ++n;
    }
  }
  return n;
}

LegAngles Kinematics::leg_of(int foot, const JointAngles& q) {
  const int first = foot == kRight ? JointIndex::kRightLeg : JointIndex::kLeftLeg;
  LegAngles l{};
  for (int i = 0; i < 6; ++i) l[static_cast<std::size_t>(i)] = q[static_cast<std::size_t>(first + i)];
  return l;
}

void Kinematics::set_leg(int foot, const LegAngles& q_leg, JointAngles& q) {
  const int first = foot == kRight ? JointIndex::kRightLeg : JointIndex::kLeftLeg;
  for (int i = 0; i < 6; ++i) q[static_cast<std::size_t>(first + i)] = q_leg[static_cast<std::size_t>(i)];
}

Eigen::Vector2d roll_pitch_of(const Eigen::Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0))};
}

}  // namespace biped::controller
