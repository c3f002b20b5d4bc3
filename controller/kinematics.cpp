#include "controller/kinematics.h"

#include <algorithm>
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
  }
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
  if (X_BS_out != nullptr) *X_BS_out = X_BS;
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

LegIkStatus Kinematics::solve_leg_ik(int foot, const Eigen::Isometry3d& X_WB, const Eigen::Isometry3d& X_WS_target,
                                     const LegAngles& q_init, LegAngles& q_out, const LegIkOptions& options) const {
  const LegData& leg = legs_[static_cast<std::size_t>(foot)];
  LegIkStatus st;
  const Eigen::Isometry3d X_BT = X_WB.inverse() * X_WS_target;
  const Eigen::Vector3d p_B_ankle = (X_BT * leg.X_AS.inverse()).translation();
  st.unreachable = (p_B_ankle - leg.p_B_hip).norm() > leg.reach_m * (1.0 + 1e-9);

  Eigen::Matrix<double, 6, 1> q;
  for (int i = 0; i < 6; ++i) q(i) = q_init[static_cast<std::size_t>(i)];
  LegAngles qa{};
  std::uint8_t held = 0;  // clamp_to_limits: joints the last step pushed beyond a limit
  for (int it = 0;; ++it) {
    for (int i = 0; i < 6; ++i) qa[static_cast<std::size_t>(i)] = q(i);
    Eigen::Isometry3d X_BS;
    const LegJacobian J = leg_jacobian_in_waist(foot, qa, &X_BS);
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

WaistForComResult Kinematics::solve_waist_for_com(const Eigen::Vector3d& com_des_W, const Eigen::Matrix3d& R_WB,
                                                  const Eigen::Isometry3d& X_WS_right, const Eigen::Isometry3d& X_WS_left,
                                                  const Eigen::Vector3d& waist_position_guess_W, JointAngles& q,
                                                  KinematicsState& state, const WaistForComOptions& options) const {
  WaistForComResult r;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = R_WB;
  X_WB.translation() = waist_position_guess_W;
  for (;;) {
    r.leg[kRight] = solve_leg_ik(kRight, X_WB, X_WS_right, q, options.leg_ik);
    r.leg[kLeft] = solve_leg_ik(kLeft, X_WB, X_WS_left, q, options.leg_ik);
    forward(X_WB, q, state);
    const Eigen::Vector3d err = com_des_W - state.com_W;
    r.com_residual_m = err.norm();
    if (r.com_residual_m < options.com_tolerance_m || r.iterations >= options.max_iterations ||
        !std::isfinite(r.com_residual_m)) {
      break;
    }
    X_WB.translation() += options.gain * err;
    ++r.iterations;
  }
  r.waist_position_W = X_WB.translation();
  r.com_W = state.com_W;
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
