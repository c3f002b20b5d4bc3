// dWorldStep's equations for a robot whose hinges form a tree, solved along the tree.
//
// ODE's dWorldStep builds one dense LCP over every constraint row (for the locked robot standing:
// 60 hinge rows, 12 motor rows, 24 contact rows) and factors it whole. The hinge and motor rows
// of a tree of bodies can instead be eliminated body by body (Baraff 1996, "Linear-time dynamics
// using Lagrange multipliers"), leaving a small LCP over the rows with bounds (contacts, joint
// limits, saturated motors). TreeStepper does that with the same equations: ODE's hinge rows
// (ball-and-socket and axis alignment, world ERP and CFM), its motor and limit row (dParamVel,
// dParamFMax, the stops with their ERP and CFM, the explicit motor torque against a limit), its
// contact rows (normal with soft ERP and CFM, the surface layer and the correcting-velocity cap,
// two friction rows bounded by mu times the normal force, ODE's friction directions), ODE's
// implicit gyroscopic torque and its semi-implicit Euler step, and by default ODE's way of
// bounding friction (by the normal forces of the solve without friction). Only the order of
// floating-point operations differs from dWorldStep; the LCP's solution is the same (a box LCP
// with a positive definite matrix has one).
#pragma once

#include <ode/ode.h>

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace biped::sim {

/// One contact point: dCollide's geometry (the normal pointing into `body`), the robot body it
/// touches (index into the stepper's bodies; the other side is the static world) and ODE's
/// dContactApprox1 | dContactSoftERP | dContactSoftCFM surface.
struct TreeContact {
  dContactGeom geom{};
  int body = -1;
  double mu = 0.0;
  double soft_erp = 0.0;
  double soft_cfm = 0.0;
  dJointFeedback* feedback = nullptr;  ///< filled like ODE's contact feedback (f1, t1), may be null
};

class TreeStepper {
 public:
  /// How a friction row is bounded by its contact's normal force.
  enum class Friction {
    /// As ODE's dWorldStep: by mu times the normal force solved without friction, then fixed
    /// (so the friction can end up outside mu times the final normal force).
    kFirstNormalForces,
    /// By mu times the final normal force: the friction pyramid holds.
    kFinalNormalForces,
  };
  /// `bodies` and `hinges` of one ODE world; every hinge joins two of the bodies (body 1 the
  /// parent, body 2 the child), every body but one (the root) is the child of exactly one hinge.
  /// The hinges' anchors and axes are read now (their parameters at every solve). The hinges are
  /// disabled in the ODE world: the stepper applies their forces itself. `hinge_feedback[i]`
  /// receives what hinge i transmits, like ODE's joint feedback. Throws std::invalid_argument
  /// when the bodies and hinges are not such a tree.
  TreeStepper(dWorldID world, const std::vector<dBodyID>& bodies, const std::vector<dJointID>& hinges,
              const std::vector<dJointFeedback*>& hinge_feedback,
              Friction friction = Friction::kFirstNormalForces);

  /// Builds this step's rows from the bodies' state, the force accumulators (dBodyAddForce and
  /// friends), the hinges' parameters and `contacts`, and solves for the constraint forces; fills
  /// the feedback. Does not move anything: it may be called again (with other hinge parameters)
  /// before integrate().
  void solve(double step_s, const std::vector<TreeContact>& contacts);
  /// Moves the bodies by the last solve's forces, as dWorldStep does (velocities first, then
  /// positions and orientations from the new velocities), and clears the force accumulators.
  void integrate(double step_s);

  /// Active-set passes of the last solve's LCP, over all its friction rounds (2 when the guess
  /// from the step before held).
  int last_lcp_passes() const { return last_passes_; }
  /// Solves whose friction bounds (mu times the normal forces) were still changing after the
  /// round limit: their friction may lie a little outside the pyramid.
  std::uint64_t unsettled_friction_solves() const { return unsettled_friction_; }
  /// Solves whose LCP did not settle either way and were finished by projected Gauss-Seidel
  /// (diagnostics; 0 in the tests).
  std::uint64_t lcp_fallbacks() const { return fallbacks_; }

  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;

 private:
  struct Body {
    dBodyID id = nullptr;
    double mass = 0.0;
    Eigen::Matrix3d I_body = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d I_body_inv = Eigen::Matrix3d::Zero();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Vec6 v = Vec6::Zero();      ///< linear, angular velocity
    Vec6 fe = Vec6::Zero();     ///< external force and torque (accumulators, gravity, gyroscopic)
    Vec6 fc = Vec6::Zero();     ///< constraint force and torque of the last solve
    Eigen::Matrix3d I_inv_world = Eigen::Matrix3d::Zero();
    Vec6 tmp = Vec6::Zero();    ///< M^-1 fe + v / h
  };
  struct Hinge {
    dJointID id = nullptr;
    int body1 = -1, body2 = -1;
    Eigen::Vector3d anchor1 = Eigen::Vector3d::Zero(), anchor2 = Eigen::Vector3d::Zero();  ///< body frames
    Eigen::Vector3d axis1 = Eigen::Vector3d::Zero(), axis2 = Eigen::Vector3d::Zero();      ///< body frames
    dJointFeedback* feedback = nullptr;
    // This step's rows (0-2 ball, 3-4 axis, 5 the motor or limit row when unbounded, else none).
    Mat6 J1 = Mat6::Zero(), J2 = Mat6::Zero();  ///< rows x (linear, angular)
    Vec6 b = Vec6::Zero();                      ///< the LCP's right-hand side per row
    Vec6 cfm_h = Vec6::Zero();                  ///< cfm / h per row (1 for the unused row)
    int bounded_row = -1;                       ///< index of its motor / limit row among the bounded rows
  };
  /// A row with bounds: a contact row or a hinge's motor / limit row.
  struct Row {
    int body1 = -1, body2 = -1;
    Vec6 J1 = Vec6::Zero(), J2 = Vec6::Zero();
    double b = 0.0, cfm_h = 0.0, lo = 0.0, hi = 0.0;
    int findex = -1;   ///< friction row: its normal row
    int contact = -1;  ///< contact index, -1 for a hinge row
    int hinge = -1;
  };

  void build_rows(double h, const std::vector<TreeContact>& contacts);
  void factor();
  /// Solves the tree's system for a right-hand side given per node (bodies then hinges).
  void tree_solve(std::vector<Vec6>& r) const;
  void schur();
  void solve_lcp();
  /// Active-set passes from state_ on S_ lambda = bB_ + w with the bounds fixed_lo_ / fixed_hi_
  /// (a box LCP, S_ positive definite). True when it settled.
  bool active_set(int max_passes);
  /// With the rows held as the last active_set left them, the friction rows held at mu times
  /// their normal's force as unknowns: true (and lambdaB_ set) when that solution keeps every
  /// row's conditions.
  bool coupled_solution();
  /// A held friction row's value per unit of its normal's force: its upper or lower bound
  /// factor (mu), by its state.
  double held_friction_factor(int i) const;
  /// index_, K_ and k_rhs_ for the rows free in state_ (see the definition); returns their count.
  int assemble_free_rows(bool couple_friction);
  void distribute(const std::vector<TreeContact>& contacts);

  dWorldID world_ = nullptr;
  Friction friction_ = Friction::kFirstNormalForces;
  std::vector<Body> bodies_;
  std::vector<Hinge> hinges_;
  std::vector<Row> rows_;
  // The tree: nodes 0..nb-1 bodies, nb.. hinges; parent node of each (-1 for the root); the
  // elimination order (every node after its descendants).
  std::vector<int> parent_;
  std::vector<int> order_;
  std::vector<Mat6> D_, Dinv_, C_, L_;  ///< per node: pivot block, its inverse, coupling to parent, Dinv C
  // Scratch, sized at construction or grown once.
  std::vector<Vec6> rhs_;
  std::vector<std::vector<Vec6>> unit_solutions_;  ///< per contact body: 6 solves, body parts
  std::vector<int> contact_bodies_;                 ///< bodies with contacts this step
  std::vector<int> contact_body_slot_;              ///< body -> slot in contact_bodies_, -1
  std::vector<Vec6> contact_row_response_;          ///< per contact body: one contact row's P J^T there
  std::vector<int> guess_;                          ///< the states the LCP started from
  Eigen::MatrixXd S_;
  Eigen::VectorXd bB_, lambdaB_, w_;
  std::vector<int> state_, next_state_, previous_state_, index_;
  std::vector<double> fixed_lo_, fixed_hi_;
  Eigen::MatrixXd K_;
  Eigen::VectorXd k_rhs_, k_x_, trial_;
  std::vector<int> kind_, previous_kind_;
  Eigen::VectorXd previous_lambda_;
  int last_passes_ = 0;
  std::uint64_t fallbacks_ = 0;
  std::uint64_t unsettled_friction_ = 0;
};

}  // namespace biped::sim
