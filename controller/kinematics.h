// Kinematics of the biped for the walking controller: forward kinematics of the whole tree,
// whole-body centre of mass, 6-DOF leg inverse kinematics and the waist-for-COM solve.
//
// Model/Data split (see notes/style.md): `Kinematics` is built once from a parsed RobotModel
// and never changes; every per-tick result lives in a `KinematicsState` the caller owns
// (created once with Kinematics::make_state()). After construction no call allocates heap
// memory: the state's arrays are sized up front and the leg solvers work on fixed-size
// Eigen types on the stack.
//
// Frames: W world, B waist (the free-floating root, link 0), L a link, F a named frame
// (sole, force sensor, IMU), S a sole frame. X_AB is the pose of B in A (Eigen::Isometry3d),
// p in m, angles in rad. Joint arrays are in kJointNames order.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "robot/robot_model.h"

namespace biped::controller {

/// All actuated joint angles in kJointNames order, rad.
using JointAngles = std::array<double, kNumJoints>;
/// The 6 angles of one leg, hip yaw to ankle roll (JointIndex::kRightLeg / kLeftLeg order), rad.
using LegAngles = std::array<double, JointIndex::kLegJoints>;
/// Spatial Jacobian of one leg: rows [v; w] (linear velocity of the sole frame's origin, then
/// angular velocity), columns the 6 leg joints; units m/rad and rad/rad.
using LegJacobian = Eigen::Matrix<double, 6, 6>;

/// Options of the damped-Newton leg inverse kinematics.
struct LegIkOptions {
  int max_iterations = 50;                ///< Newton iterations at most, [1, 1000]
  double position_tolerance_m = 1e-11;    ///< converged when the position error is below, (0, 1e-2]
  double rotation_tolerance_rad = 1e-11;  ///< and the rotation error is below, (0, 1e-2]
  /// Levenberg-Marquardt damping: lambda^2 = damping * |error|^2 (vanishes at the solution, so the
  /// last steps are plain Newton steps), [0, 1e3].
  double damping = 1e-2;
  double max_step_rad = 0.4;  ///< largest change of any joint in one iteration, (0, 3.2]
  /// Every iterate is clamped into the joint limits, so the returned angles always lie within
  /// them: a target out of reach (a stretched leg) gives the closest pose with the joint held at
  /// its limit (the knee straight), not an iterate through the singularity with the knee bent
  /// backwards (which position servos cannot follow and turn into a jerk of the foot).
  /// limit_hit / limit_mask / limit_joint then name the joints held at a limit by the last step.
  bool clamp_to_limits = false;
  /// Start the Newton iterations from the closed-form solution when the leg has the structure it
  /// needs (Kinematics::has_analytic_leg_ik) and the target is within the leg's reach; q_init then
  /// only seeds the hip-yaw iteration and picks the knee's branch, and Newton usually finds itself
  /// converged at iteration 0. Off, on a leg of another structure or for a target out of reach,
  /// Newton starts from q_init.
  bool analytic_start = true;
  /// Throws InputError naming the field, the value and the allowed range.
  void validate() const;
};

/// Outcome of one leg IK solve. Joint limits are reported, never silently applied: unclamped, the
/// returned angles may lie beyond them (limit_hit); with LegIkOptions::clamp_to_limits, asked for
/// by the caller, they are applied and the joints held at them are reported.
struct LegIkStatus {
  bool converged = false;             ///< both residuals below their tolerances
  int iterations = 0;                 ///< Newton iterations done
  double position_residual_m = 0.0;   ///< |p_target - p_sole| at the returned angles, m
  double rotation_residual_rad = 0.0; ///< angle of R_target * R_sole^T at the returned angles, rad
  /// The ankle point of the target is farther from the hip than the leg's length (an upper bound
  /// from the model's link offsets); the solver still runs and returns its closest iterate.
  bool unreachable = false;
  bool limit_hit = false;  ///< a returned angle lies outside [lower, upper] of its joint (clamp_to_limits: was held at it)
  int limit_joint = -1;    ///< actuated index (kJointNames) of the first such joint, -1 when none
  std::uint8_t limit_mask = 0;  ///< bit i set when leg joint i (0 hip yaw .. 5 ankle roll) is outside
};

/// Options of solve_waist_for_com.
struct WaistForComOptions {
  int max_iterations = 30;        ///< fixed-point iterations at most, [1, 1000]
  double com_tolerance_m = 1e-9;  ///< converged when |com_des - com| is below, (0, 1e-2]
  /// Each iteration moves the waist by gain * J^-1 (com_des - com), (0, 2]. J is the Jacobian of
  /// the COM with respect to the waist position with the soles held (com_jacobian), computed at
  /// the first iterate; the identity when com_jacobian is off or it cannot be computed (a leg at
  /// its singularity).
  double gain = 1.0;
  bool com_jacobian = true;
  /// On return `state` holds the forward kinematics of the returned posture. Off, `state` is only
  /// scratch memory and the result's COM comes from the legs' chains and the cached upper body.
  bool forward_state = true;
  LegIkOptions leg_ik;  ///< options of the two leg solves done in every iteration
  /// Throws InputError naming the field, the value and the allowed range.
  void validate() const;
};

/// Outcome of solve_waist_for_com.
struct WaistForComResult {
  bool converged = false;  ///< COM within tolerance and both legs' IK converged
  int iterations = 0;      ///< waist updates done
  Eigen::Vector3d waist_position_W = Eigen::Vector3d::Zero();  ///< waist origin in world, m
  Eigen::Vector3d com_W = Eigen::Vector3d::Zero();             ///< achieved whole-body COM in world, m
  double com_residual_m = 0.0;                                 ///< |com_des - com_W|, m
  std::array<LegIkStatus, 2> leg;                              ///< last leg solves, indexed by Foot
};

class Kinematics;

/// Per-tick results of Kinematics::forward (the "Data"). Create with Kinematics::make_state();
/// all members are sized there and never resized.
struct KinematicsState {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< waist pose in world used by the last forward()
  JointAngles q{};                                         ///< joint angles used by the last forward(), rad
  std::vector<Eigen::Isometry3d> X_WL;  ///< pose of every link in world, RobotModel::links order
  std::vector<Eigen::Isometry3d> X_WF;  ///< pose of every named frame in world, RobotModel::frames order
  Eigen::Vector3d com_W = Eigen::Vector3d::Zero();  ///< whole-body centre of mass in world, m
  double mass_kg = 0.0;                             ///< total mass, kg
  /// Cache of solve_waist_for_com: mass times COM (kg m, waist frame) of the links outside the
  /// legs, valid for the joint angles upper_q (only the non-leg entries are compared).
  bool upper_valid = false;
  JointAngles upper_q{};
  Eigen::Vector3d upper_moment_B = Eigen::Vector3d::Zero();
};

/// The kinematic tree, precomputed once from a RobotModel (the "Model"). Immutable; all
/// methods are const and safe to call from several states.
class Kinematics {
 public:
  /// Builds the tree. Throws InputError when the model lacks what the controller needs (the
  /// sole/sensor frames, legs whose chain from the waist to the sole is not exactly the 6 leg
  /// joints of kJointNames, links not ordered parents first).
  explicit Kinematics(const RobotModel& model);

  /// A state sized for this model (the only allocating call besides the constructor).
  KinematicsState make_state() const;

  int num_links() const { return static_cast<int>(links_.size()); }
  int num_frames() const { return static_cast<int>(frames_.size()); }
  /// Index into KinematicsState::X_WL, -1 when absent (string search: call at setup, not per tick).
  int link_index(const std::string& name) const;
  /// Index into KinematicsState::X_WF, -1 when absent (string search: call at setup, not per tick).
  int frame_index(const std::string& name) const;
  const std::string& link_name(int link) const { return links_[static_cast<std::size_t>(link)].name; }
  const std::string& frame_name(int frame) const { return frames_[static_cast<std::size_t>(frame)].name; }
  /// Frame index of the sole frame (R_SOLE / L_SOLE) of a foot (Foot: 0 right, 1 left).
  int sole_frame(int foot) const { return legs_[static_cast<std::size_t>(foot)].sole_frame; }
  /// Frame index of the ankle force sensor frame (R_ANKLE_FT / L_ANKLE_FT) of a foot.
  int ankle_ft_frame(int foot) const { return legs_[static_cast<std::size_t>(foot)].ankle_ft_frame; }
  /// Link index of the ankle link of a foot (child of the ankle roll joint; its frame origin is
  /// the ankle joint's origin).
  int ankle_link(int foot) const { return legs_[static_cast<std::size_t>(foot)].ankle_link; }
  /// Frame index of the waist IMU.
  int imu_frame() const { return imu_frame_; }
  /// How stretched a leg would be with its sole at X_WS and the waist at X_WB: the distance
  /// from the hip to the ankle over the leg's reach (an upper bound on that distance from the
  /// model's link offsets, so below 1 in every pose; HRP-2's leg hanging straight down is 0.946,
  /// turned sideways a straight leg reaches further).
  double leg_extension(int foot, const Eigen::Isometry3d& X_WB, const Eigen::Isometry3d& X_WS) const;
  /// Whether a foot's leg admits the closed-form IK (LegIkOptions::analytic_start): at the zero
  /// pose, in waist axes, the joint axes are z, x, y, y, y, x (each of either sign); the hip roll
  /// and pitch axes intersect (the hip point), so do the ankle pitch and roll axes (the ankle
  /// point); the knee axis crosses the straight line from the hip point down to the ankle point,
  /// between them. The yaw axis may be offset from the hip point.
  bool has_analytic_leg_ik(int foot) const { return legs_[static_cast<std::size_t>(foot)].analytic.valid; }
  /// Total mass of the model, kg.
  double total_mass_kg() const { return total_mass_kg_; }
  /// Joint limits in kJointNames order, rad.
  const JointAngles& lower_limits_rad() const { return lower_rad_; }
  const JointAngles& upper_limits_rad() const { return upper_rad_; }

  /// Forward kinematics: every link and frame pose in world, the whole-body COM and the mass,
  /// for the waist pose X_WB in world and the joint angles q (rad). Does not allocate.
  void forward(const Eigen::Isometry3d& X_WB, const JointAngles& q, KinematicsState& state) const;

  /// Pose of link `link` in world from the last forward(). Does not allocate.
  const Eigen::Isometry3d& link_pose(const KinematicsState& state, int link) const {
    return state.X_WL[static_cast<std::size_t>(link)];
  }
  /// Pose of named frame `frame` in world from the last forward(). Does not allocate.
  const Eigen::Isometry3d& frame_pose(const KinematicsState& state, int frame) const {
    return state.X_WF[static_cast<std::size_t>(frame)];
  }

  /// Pose X_BF of named frame `frame` in the waist frame, from the joint angles alone (walks only
  /// the frame's chain to the waist, no state needed). Does not allocate.
  Eigen::Isometry3d frame_in_waist(int frame, const JointAngles& q) const;
  /// Pose X_BS of a foot's sole frame in the waist frame from that leg's 6 angles. Does not allocate.
  Eigen::Isometry3d sole_in_waist(int foot, const LegAngles& q_leg) const;
  /// Pose X_BA of a foot's ankle force-sensor frame in the waist frame from the leg's 6 angles.
  Eigen::Isometry3d ankle_ft_in_waist(int foot, const LegAngles& q_leg) const;

  /// The leg Jacobian of the sole frame relative to the waist: rows [v; w] of the sole origin's
  /// velocity and the sole's angular velocity, both expressed in waist axes (B), for the leg's 6
  /// joint rates. Also returns X_BS at q_leg when X_BS is non-null. Does not allocate.
  LegJacobian leg_jacobian_in_waist(int foot, const LegAngles& q_leg, Eigen::Isometry3d* X_BS = nullptr) const;
  /// The same Jacobian expressed in world axes for a waist held at X_WB (rows rotated by R_WB).
  LegJacobian leg_jacobian(int foot, const Eigen::Isometry3d& X_WB, const LegAngles& q_leg) const;

  /// The closed-form leg IK (has_analytic_leg_ik must hold): the 6 angles that put the sole at
  /// X_BS_target (waist frame), the hip yaw found by a scalar iteration seeded with q_init[0], the
  /// knee's branch the one within its limits (or the one of q_init's sign). A target out of reach
  /// (the hip-ankle distance beyond the straight or the folded knee) gives the straight (folded)
  /// knee pointing at it and sets *in_reach false. Never clamps to the limits. Does not allocate.
  LegAngles analytic_leg_ik(int foot, const Eigen::Isometry3d& X_BS_target, const LegAngles& q_init,
                            bool* in_reach = nullptr) const;

  /// Leg inverse kinematics: the 6 angles q_out that put the foot's sole frame at X_WS_target
  /// (world) for a waist at X_WB (world), by damped Newton started from q_init (or from the
  /// closed-form solution, LegIkOptions::analytic_start). The result is
  /// never clipped to the joint limits: the status reports violations (use clamp_leg). q_out may
  /// alias q_init. Does not allocate, never throws.
  LegIkStatus solve_leg_ik(int foot, const Eigen::Isometry3d& X_WB, const Eigen::Isometry3d& X_WS_target,
                           const LegAngles& q_init, LegAngles& q_out, const LegIkOptions& options = {}) const;
  /// The same on a full joint array: the foot's 6 entries of q are the initial guess and are
  /// replaced by the solution; the other entries are untouched.
  LegIkStatus solve_leg_ik(int foot, const Eigen::Isometry3d& X_WB, const Eigen::Isometry3d& X_WS_target,
                           JointAngles& q, const LegIkOptions& options = {}) const;

  /// Finds the waist position (world) that puts the whole-body COM at com_des_W, for the waist
  /// orientation R_WB and both sole poses X_WS_right / X_WS_left given in world: iterations
  /// waist += gain * J^-1 (com_des - com) (WaistForComOptions), re-solving both legs' IK each
  /// time, with the chest, head and arms held at the angles in q. On entry q holds those angles and
  /// the legs' warm start; on return the solved angles. `state` holds the forward kinematics of
  /// the returned posture (WaistForComOptions::forward_state) and caches the upper body's mass
  /// moment between calls. Does not allocate, never throws.
  WaistForComResult solve_waist_for_com(const Eigen::Vector3d& com_des_W, const Eigen::Matrix3d& R_WB,
                                        const Eigen::Isometry3d& X_WS_right, const Eigen::Isometry3d& X_WS_left,
                                        const Eigen::Vector3d& waist_position_guess_W, JointAngles& q,
                                        KinematicsState& state, const WaistForComOptions& options = {}) const;

  /// Clamps a leg's 6 angles into their joint limits; returns the mask of clamped joints (bit i
  /// for leg joint i).
  std::uint8_t clamp_leg(int foot, LegAngles& q_leg) const;
  /// Clamps all 30 angles into their joint limits; returns the number of clamped joints.
  int clamp_all(JointAngles& q) const;
  /// Mask of a leg's joints outside their limits (bit i for leg joint i), without changing them.
  std::uint8_t leg_limit_mask(int foot, const LegAngles& q_leg) const;

  /// The leg's 6 angles taken from a full joint array.
  static LegAngles leg_of(int foot, const JointAngles& q);
  /// Writes a leg's 6 angles into a full joint array.
  static void set_leg(int foot, const LegAngles& q_leg, JointAngles& q);

 private:
  /// Longest chain of joints (revolute and fixed) from the waist to a sole frame.
  static constexpr int kMaxLegChain = 16;

  struct LinkData {
    std::string name;
    int parent = -1;           ///< parent link, -1 for the waist
    int actuated = -1;         ///< kJointNames index of the parent joint, -1 for fixed/root
    Eigen::Matrix3d R_PJ = Eigen::Matrix3d::Identity();  ///< joint frame rotation in the parent link
    Eigen::Vector3d p_PJ = Eigen::Vector3d::Zero();      ///< joint frame origin in the parent link, m
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();     ///< unit axis in the joint (= child) frame
    double mass_kg = 0.0;
    Eigen::Vector3d com_m = Eigen::Vector3d::Zero();     ///< COM in the link frame, m
  };
  struct FrameData {
    std::string name;
    int link = -1;
    Eigen::Isometry3d X_LF = Eigen::Isometry3d::Identity();
  };
  struct LegData {
    int sole_frame = -1;
    int ankle_ft_frame = -1;
    int ankle_link = -1;
    int first_joint = 0;  ///< kJointNames index of the leg's hip yaw
    int chain_length = 0;  ///< links from the waist's child to the sole's link
    std::array<int, kMaxLegChain> chain{};     ///< link indices, root side first
    std::array<int, kMaxLegChain> leg_slot{};  ///< 0..5 for the leg's revolute joints, -1 for fixed
    Eigen::Isometry3d X_AS = Eigen::Isometry3d::Identity();  ///< sole in the ankle link (last revolute's child)
    Eigen::Vector3d p_B_hip = Eigen::Vector3d::Zero();  ///< hip yaw joint origin in the waist, m
    double reach_m = 0.0;  ///< upper bound on |ankle origin - hip origin|, m
    /// Mass (kg) and mass times COM (kg m, in the link's frame) of each chain link, with the links
    /// fixed to it that are not on the chain.
    std::array<double, kMaxLegChain> chain_mass_kg{};
    std::array<Eigen::Vector3d, kMaxLegChain> chain_moment{};
    /// Geometry of the closed-form IK, all at the zero pose in the waist frame (see
    /// has_analytic_leg_ik). With signed angles t_i = sign[i] * q_i the sole's rotation is
    /// Rz(t0) Rx(t1) Ry(t2 + t3 + t4) Rx(t5) R_BS0.
    struct Analytic {
      bool valid = false;
      std::array<double, 6> sign{};  ///< +1 or -1: joint i's axis is sign[i] times its waist axis
      Eigen::Vector3d yaw_point = Eigen::Vector3d::Zero();  ///< a point of the hip yaw axis, m
      Eigen::Vector3d hip = Eigen::Vector3d::Zero();        ///< hip roll/pitch intersection, m
      Eigen::Matrix3d R_BS0 = Eigen::Matrix3d::Identity();  ///< sole rotation
      Eigen::Vector3d ankle_in_sole = Eigen::Vector3d::Zero();  ///< ankle point in the sole frame, m
      double thigh_m = 0.0;  ///< hip point to knee axis, m
      double shank_m = 0.0;  ///< knee axis to ankle point, m
      Eigen::Vector2d down = Eigen::Vector2d::Zero();  ///< unit (x, z) direction from hip to ankle
    } analytic;
  };

  /// X_PL of link `link` for joint angle q (rad; ignored for fixed joints).
  Eigen::Isometry3d joint_transform(int link, double q) const;
  /// Pose of a leg's chain links in the waist for q_leg; fills X_BL[0..chain_length).
  void leg_chain(const LegData& leg, const LegAngles& q_leg, Eigen::Isometry3d* X_BL) const;
  /// The leg Jacobian (as leg_jacobian_in_waist) from the chain poses leg_chain gave and X_BS.
  LegJacobian leg_jacobian_of_chain(const LegData& leg, const Eigen::Isometry3d* X_BL, const Eigen::Isometry3d& X_BS) const;
  /// solve_leg_ik for a target X_BT in the waist frame; X_BL (kMaxLegChain entries) receives the
  /// chain's poses at the returned angles.
  LegIkStatus solve_leg_in_waist(int foot, const Eigen::Isometry3d& X_BT, const LegAngles& q_init, LegAngles& q_out,
                                 const LegIkOptions& options, Eigen::Isometry3d* X_BL) const;
  /// Mass times COM (kg m, waist frame) of a leg's links from its chain poses.
  Eigen::Vector3d leg_moment(const LegData& leg, const Eigen::Isometry3d* X_BL) const;
  /// d(leg_moment)/d(waist position), both in waist axes, with the sole held (3x3, kg).
  Eigen::Matrix3d leg_moment_jacobian(const LegData& leg, const Eigen::Isometry3d* X_BL) const;
  /// Mass times COM (kg m, waist frame) of the links outside the legs for the angles q, cached
  /// in state (whose X_WL it uses as scratch).
  const Eigen::Vector3d& upper_moment(const JointAngles& q, KinematicsState& state) const;
  /// Fills leg.analytic when the leg has the structure of has_analytic_leg_ik.
  void derive_analytic_leg(LegData& leg) const;
  /// The hip yaw the closed form gives for a guessed hip yaw t0 (signed, see LegData::Analytic),
  /// with the other 5 signed angles in t; R_des and p_ankle are the target's rotation (times
  /// R_BS0^T) and ankle point in the waist frame.
  double analytic_leg_pass(const LegData::Analytic& g, double t0, const Eigen::Matrix3d& R_des,
                           const Eigen::Vector3d& p_ankle, double knee_branch, std::array<double, 6>& t,
                           bool& in_reach) const;

  std::vector<LinkData> links_;
  std::vector<FrameData> frames_;
  std::array<LegData, 2> legs_;
  /// Links outside the legs' subtrees, parents first (the waist, 0, not included).
  std::vector<int> upper_links_;
  /// Every link of a leg's subtree is on the chain or fixed to a chain link, so the legs' mass
  /// follows from the chains alone (else solve_waist_for_com runs forward() in every iteration).
  bool legs_lumped_ = true;
  int imu_frame_ = -1;
  double total_mass_kg_ = 0.0;
  JointAngles lower_rad_{};
  JointAngles upper_rad_{};
};

/// Roll and pitch (rad) of a rotation R = Ry(pitch) Rx(roll) (yaw left out; pitch + = nose /
/// toe down): the waist's tilt from its attitude, a sole's from its pose.
Eigen::Vector2d roll_pitch_of(const Eigen::Matrix3d& R);

}  // namespace biped::controller
