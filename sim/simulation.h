// The ODE simulation of the HRP-2-like robot. A controller drives it only with JointCommands
// and reads it only through SensorFrames; GroundTruth is for logs and evaluation.
#pragma once

#include <ode/ode.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "robot/robot_model.h"
#include "robot/sensor_frame.h"
#include "sim/sim_params.h"
#include "sim/terrain.h"
#include "sim/tree_stepper.h"

namespace biped::sim {

/// Which joints are simulated. kLocked fuses the chest, head and arms into the waist body at
/// their initial posture (combined mass and inertia); their encoders then read that posture.
enum class UpperBody { kLocked, kFull };

/// Up to this many contact points are reported per foot in GroundTruth.
constexpr int kMaxTruthContacts = 16;

/// What really happened in the simulation, for logs and evaluation. Never given to a controller.
struct GroundTruth {
  std::uint64_t tick = 0;
  double time_s = 0.0;
  Eigen::Isometry3d X_W_waist = Eigen::Isometry3d::Identity();  ///< waist link pose in world
  Eigen::Vector3d waist_velocity_m_s = Eigen::Vector3d::Zero();  ///< of the waist link origin, world
  Eigen::Vector3d waist_angular_velocity_rad_s = Eigen::Vector3d::Zero();  ///< world frame
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();               ///< whole-body centre of mass, world
  Eigen::Vector3d com_velocity_m_s = Eigen::Vector3d::Zero();
  /// Per foot (Foot index): total contact force on the foot and torque about the world origin,
  /// world frame, averaged over the control period.
  std::array<Eigen::Vector3d, 2> contact_force_n{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> contact_torque_origin_nm{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  /// Contact points of the last physics step, world frame.
  std::array<std::array<Eigen::Vector3d, kMaxTruthContacts>, 2> contact_points_m{};
  std::array<int, 2> contact_count{};
  /// True ZMP on the z = 0 plane from all foot contact forces (NaN without vertical force).
  Eigen::Vector2d zmp_m = Eigen::Vector2d::Zero();
  /// Sole frame poses (R_SOLE, L_SOLE) in world.
  std::array<Eigen::Isometry3d, 2> X_W_sole{};
  /// Pose of every link of the model (RobotModel::links order), world frame.
  std::vector<Eigen::Isometry3d> link_poses;
};

/// Where the simulation's time goes (wall seconds, steady clock), summed over all physics steps
/// since the start; filled only when SimSetup::profile_step_parts is true (bench_sim).
struct StepPartCost {
  double servos_s = 0.0;          ///< servo commands: motor velocities and bounds per hinge
  double collision_s = 0.0;       ///< dSpaceCollide2 and the merging of duplicate points
  double contact_joints_s = 0.0;  ///< creating the contact joints
  double solver_s = 0.0;          ///< dWorldStep / dWorldQuickStep, repeated steps included
  double feedback_s = 0.0;        ///< servo saturation check, sensor and contact wrench sums, emptying the contact group
  double sampling_s = 0.0;        ///< sensor frame and ground truth, once per control period
  std::uint64_t physics_steps = 0;
  std::uint64_t contact_points = 0;  ///< summed over physics steps
};

/// Setup of one simulation run.
struct SimSetup {
  SimParams params;
  UpperBody upper_body = UpperBody::kLocked;
  std::vector<TerrainTile> terrain;
  std::uint64_t seed = 1;
  std::array<double, kNumJoints> initial_q_rad{};  ///< initial posture, e.g. half_sitting_posture()
  Eigen::Vector2d initial_waist_xy_m = Eigen::Vector2d::Zero();
  /// Measure the cost of each part of the step (step_part_cost()); costs a few clock reads
  /// per physics step. Not a parameter-file key.
  bool profile_step_parts = false;
};

/// One simulated robot in its own ODE world. Not copyable. Independent instances may run on
/// different threads (with the tree_step and world_step steppers; see README on quick_step).
class Simulation {
 public:
  /// Builds the world: bodies, hinges with limits and servos, terrain; places the robot in its
  /// initial posture with the lowest sole on the terrain. Throws InputError on bad parameters.
  Simulation(const RobotModel& model, const SimSetup& setup);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Runs one control period (control period / physics step physics steps) with the servos
  /// tracking `command` (linearly interpolated from the previous command), and returns the
  /// sensor frame sampled at its end.
  const SensorFrame& step(const JointCommand& command);

  /// The latest sensor frame (tick 0: the initial state, before any step).
  const SensorFrame& sensors() const { return sensors_; }
  const GroundTruth& truth() const { return truth_; }
  const RobotModel& model() const { return model_; }
  /// True when link `link` (RobotModel::links index) is simulated as one rigid body with its
  /// parent link (the upper body when it is locked): its pose relative to the parent never
  /// changes. False for the root and for every link whose joint moves.
  bool link_rigid_to_parent(std::size_t link) const;
  double time_s() const;
  std::uint64_t tick() const { return tick_; }
  int physics_steps_per_tick() const { return substeps_; }
  /// Physics steps so far that were solved a second time because an unbounded servo would have
  /// exceeded its torque limit (diagnostics and tests).
  std::uint64_t repeated_physics_steps() const { return repeated_steps_; }
  /// Messages ODE printed while this simulation stepped (solver warnings such as "LCP internal
  /// error"); each also goes to stderr as ODE prints it. With tree_step: the physics steps whose
  /// LCP the tree stepper finished by projected Gauss-Seidel or whose friction bounds had not
  /// settled (TreeStepper::lcp_fallbacks, unsettled_friction_solves), counted, not printed.
  std::uint64_t solver_messages() const {
    return solver_messages_ + (tree_ ? tree_->lcp_fallbacks() + tree_->unsettled_friction_solves() : 0);
  }
  /// The largest distance, now, between a hinge's anchor as its parent body has it and as its
  /// child has it: how far the solver lets the joints come apart (the stepper's accuracy), m.
  double max_hinge_anchor_error_m() const;
  /// The cost of each part of the step so far (zeros unless SimSetup::profile_step_parts).
  const StepPartCost& step_part_cost() const { return part_cost_; }

  /// Test only: a constant external force (world frame, N) applied at `point_W` (world) on the
  /// waist body at every physics step until cleared. Used by the sensor tests; no command uses it.
  void set_test_push_on_waist(const Eigen::Vector3d& force_W_n, const Eigen::Vector3d& point_W_m);
  void clear_test_push() { push_active_ = false; }

 private:
  struct BodyInfo {
    dBodyID body = nullptr;
    int link = -1;                                   ///< the link whose frame the body follows
    Eigen::Vector3d com_in_link = Eigen::Vector3d::Zero();
    int plate_of_foot = -1;  ///< a sole plate (sim.foot_compliance): the foot, else -1
  };
  /// One simulated hinge and its servo. The servo is ODE's hinge motor (a velocity row whose
  /// torque is bounded by the URDF effort). A bounded row costs the Dantzig solver an incremental
  /// update per step, an unbounded one joins the initial factorisation almost for free, so the
  /// motor runs unbounded (dParamFMax = dInfinity) while its torque stays within the effort and
  /// switches to the bounded form only when it would exceed it (see physics_step): the same
  /// LCP solution as always bounded, at a fraction of the cost.
  struct HingeInfo {
    dJointID joint = nullptr;
    int actuated = -1;
    double effort_nm = 0.0;
    double velocity_limit_rad_s = 0.0;
    double lower_rad = 0.0;         ///< joint limits (URDF)
    double upper_rad = 0.0;
    bool bounded = true;            ///< motor row currently has dParamFMax = effort_nm
    bool keep_bounded = false;      ///< saturated at the end of the last physics step
    Eigen::Vector3d axis_W = Eigen::Vector3d::Zero();    ///< parent-side axis at step start
    Eigen::Vector3d lever_W_m = Eigen::Vector3d::Zero();  ///< anchor - parent centre of mass, step start
  };
  /// Saved state of one body, to repeat a physics step.
  struct BodyState {
    dVector3 position;
    dQuaternion quaternion;
    dVector3 linear_velocity;
    dVector3 angular_velocity;
  };
  /// A contact point found by the collision pass, before its joint is made.
  struct PendingContact {
    dContactGeom geom;
    dBodyID robot_body = nullptr;
    int foot = -1;
    int body = -1;
  };
  /// Two contact points of one body closer than this, with normals within about 1 degree, are
  /// one contact: ODE's box-trimesh collider reports a point on an edge shared by two triangles
  /// (a tile top's diagonal, a rim) once per triangle, and two identical constraint rows make the
  /// Dantzig LCP degenerate ("LCP internal error, s <= 0"; the rows after the failure then get
  /// no force in that step).
  static constexpr double kDuplicateContactDistance_m = 1e-4;
  static constexpr double kDuplicateContactNormalCos = 0.99985;
  struct GeomTag {
    int foot = -1;  ///< Foot index for sole geoms, -1 otherwise
    int body = -1;
  };

  void build_bodies();
  void place_initial();
  void physics_step(double alpha);
  void save_bodies();
  void restore_bodies();
  double motor_torque_nm(std::size_t hinge) const;
  void sample_sensors();
  void sample_truth();
  static void near_callback(void* data, dGeomID o1, dGeomID o2);
  /// True when c is a duplicate of a contact already found for the same body (the deeper one
  /// is kept).
  bool merge_duplicate_contact(const PendingContact& c);
  /// One contact joint per pending contact, with the surface of ContactParams (tree_step: the
  /// same contacts for the tree stepper instead).
  void create_contact_joints();
  Eigen::Isometry3d body_link_pose(int body) const;
  Eigen::Vector3d imu_velocity_world() const;

  RobotModel model_;
  SimSetup setup_;
  int substeps_ = 5;
  dWorldID world_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;
  dSpaceID robot_space_ = nullptr;
  dSpaceID env_space_ = nullptr;
  dJointGroupID contact_group_ = nullptr;
  std::unique_ptr<Terrain> terrain_;

  std::vector<BodyInfo> bodies_;
  std::vector<int> body_of_link_;        ///< link -> body index
  std::vector<Eigen::Isometry3d> X_body_link_fixed_;  ///< link pose in its body's link frame (fused links)
  std::vector<HingeInfo> hinges_;
  std::array<int, kNumJoints> hinge_of_actuated_{};  ///< -1 when locked
  std::vector<dGeomID> robot_geoms_;
  std::vector<GeomTag> geom_tags_;
  std::vector<dJointFeedback> feedback_;  ///< one per contact joint of the current physics step
  std::vector<int> feedback_foot_;
  std::vector<Eigen::Vector3d> feedback_point_;
  std::vector<int> feedback_body_;
  int feedback_used_ = 0;
  std::vector<PendingContact> pending_contacts_;  ///< this physics step's contacts, duplicates merged

  std::array<int, 2> foot_link_{};
  std::array<dJointID, 2> ankle_hinge_{};          ///< hinge between each foot and the leg above it
  std::array<int, 2> ankle_hinge_index_{};         ///< its index in hinges_ (its feedback: the F/T sensor)
  std::vector<dJointFeedback> hinge_feedback_;     ///< what each hinge transmits (hinges_ order)
  /// With sim.foot_compliance: each foot's sole-plate body (bodies_ index), the compliant joint
  /// between the foot and it, and what that joint transmits (the ankle force sensor's reading).
  std::array<int, 2> plate_body_{-1, -1};
  std::array<dJointID, 2> bush_joint_{nullptr, nullptr};
  std::array<dJointFeedback, 2> bush_feedback_{};
  std::unique_ptr<TreeStepper> tree_;              ///< sim.stepper = tree_step
  std::vector<TreeContact> tree_contacts_;
  std::vector<BodyState> saved_bodies_;            ///< state at the start of the physics step
  bool unbounded_servos_ = false;                  ///< world_step or tree_step, and not servo.always_bounded
  std::uint64_t solver_messages_ = 0;
  StepPartCost part_cost_;
  std::uint64_t repeated_steps_ = 0;               ///< physics steps solved again with more bounded servos
  std::array<Eigen::Vector3d, 2> acc_ft_force_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> acc_ft_torque_origin_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<int, 2> ft_frame_{};
  std::array<int, 2> sole_frame_{};
  int imu_frame_ = -1;
  std::array<double, kNumJoints> locked_q_{};
  JointCommand previous_command_;
  JointCommand command_;

  // Contact wrench accumulated over the physics steps of one control period.
  std::array<Eigen::Vector3d, 2> acc_force_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> acc_torque_origin_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d imu_velocity_start_ = Eigen::Vector3d::Zero();

  bool push_active_ = false;
  Eigen::Vector3d push_force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d push_point_ = Eigen::Vector3d::Zero();

  std::mt19937_64 rng_;
  std::uint64_t tick_ = 0;
  SensorFrame sensors_;
  GroundTruth truth_;
};

}  // namespace biped::sim
