#include "sim/tree_stepper.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace biped::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kFree = 0, kAtLo = 1, kAtHi = 2;
// Active-set passes per box LCP; rounds of friction bounds from the normal forces; then the
// fallback.
constexpr int kFixedPasses = 200;
constexpr int kFrictionRounds = 30;
constexpr int kFallbackSweeps = 500;

Eigen::Vector3d vec(const dReal* v) { return {v[0], v[1], v[2]}; }

Eigen::Matrix3d rotation(const dReal* R) {
  Eigen::Matrix3d M;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) M(i, j) = R[4 * i + j];
  }
  return M;
}

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& a) {
  Eigen::Matrix3d M;
  M << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return M;
}

void plane_space(const Eigen::Vector3d& n, Eigen::Vector3d& p, Eigen::Vector3d& q) {
  dVector3 nn = {n.x(), n.y(), n.z(), 0}, pp, qq;
  dPlaneSpace(nn, pp, qq);
  p = vec(pp);
  q = vec(qq);
}

}  // namespace

TreeStepper::TreeStepper(dWorldID world, const std::vector<dBodyID>& bodies, const std::vector<dJointID>& hinges,
                         const std::vector<dJointFeedback*>& hinge_feedback, Friction friction)
    : world_(world), friction_(friction) {
  const int nb = static_cast<int>(bodies.size());
  const int nh = static_cast<int>(hinges.size());
  if (nb == 0 || nh != nb - 1 || hinge_feedback.size() != hinges.size()) {
    throw std::invalid_argument("TreeStepper: a tree of n bodies needs n - 1 hinges (and one feedback per hinge)");
  }
  bodies_.resize(static_cast<std::size_t>(nb));
  for (int i = 0; i < nb; ++i) {
    Body& b = bodies_[static_cast<std::size_t>(i)];
    b.id = bodies[static_cast<std::size_t>(i)];
    dMass m;
    dBodyGetMass(b.id, &m);
    b.mass = m.mass;
    b.I_body = rotation(m.I);
    b.I_body_inv = b.I_body.inverse();
  }
  const auto index_of = [&](dBodyID id) {
    for (int i = 0; i < nb; ++i) {
      if (bodies[static_cast<std::size_t>(i)] == id) return i;
    }
    return -1;
  };
  hinges_.resize(static_cast<std::size_t>(nh));
  parent_.assign(static_cast<std::size_t>(nb + nh), -1);
  for (int k = 0; k < nh; ++k) {
    Hinge& h = hinges_[static_cast<std::size_t>(k)];
    h.id = hinges[static_cast<std::size_t>(k)];
    h.feedback = hinge_feedback[static_cast<std::size_t>(k)];
    if (dJointGetType(h.id) != dJointTypeHinge) throw std::invalid_argument("TreeStepper: only hinge joints");
    h.body1 = index_of(dJointGetBody(h.id, 0));
    h.body2 = index_of(dJointGetBody(h.id, 1));
    if (h.body1 < 0 || h.body2 < 0) throw std::invalid_argument("TreeStepper: a hinge joins a body outside the tree");
    if (parent_[static_cast<std::size_t>(h.body2)] >= 0) throw std::invalid_argument("TreeStepper: a body with two parent hinges");
    parent_[static_cast<std::size_t>(h.body2)] = nb + k;
    parent_[static_cast<std::size_t>(nb + k)] = h.body1;
    const Body& b1 = bodies_[static_cast<std::size_t>(h.body1)];
    const Body& b2 = bodies_[static_cast<std::size_t>(h.body2)];
    const Eigen::Matrix3d R1 = rotation(dBodyGetRotation(b1.id)), R2 = rotation(dBodyGetRotation(b2.id));
    dVector3 a1, a2, ax;
    dJointGetHingeAnchor(h.id, a1);
    dJointGetHingeAnchor2(h.id, a2);
    dJointGetHingeAxis(h.id, ax);
    h.anchor1 = R1.transpose() * (vec(a1) - vec(dBodyGetPosition(b1.id)));
    h.anchor2 = R2.transpose() * (vec(a2) - vec(dBodyGetPosition(b2.id)));
    h.axis1 = R1.transpose() * vec(ax);
    h.axis2 = R2.transpose() * vec(ax);
    dJointDisable(h.id);
  }
  // Elimination order: a depth-first visit from the root, reversed.
  int root = -1;
  for (int i = 0; i < nb; ++i) {
    if (parent_[static_cast<std::size_t>(i)] < 0) {
      if (root >= 0) throw std::invalid_argument("TreeStepper: more than one root body");
      root = i;
    }
  }
  if (root < 0) throw std::invalid_argument("TreeStepper: the hinges form a loop");
  std::vector<std::vector<int>> children(static_cast<std::size_t>(nb + nh));
  for (int n = 0; n < nb + nh; ++n) {
    if (parent_[static_cast<std::size_t>(n)] >= 0) children[static_cast<std::size_t>(parent_[static_cast<std::size_t>(n)])].push_back(n);
  }
  std::vector<int> stack{root};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    order_.push_back(n);
    for (int c : children[static_cast<std::size_t>(n)]) stack.push_back(c);
  }
  if (static_cast<int>(order_.size()) != nb + nh) throw std::invalid_argument("TreeStepper: not every body is reached from the root");
  std::reverse(order_.begin(), order_.end());
  D_.assign(order_.size(), Mat6::Zero());
  Dinv_ = C_ = L_ = D_;
  rhs_.assign(order_.size(), Vec6::Zero());
  contact_body_slot_.assign(static_cast<std::size_t>(nb), -1);
}

void TreeStepper::solve(double step_s, const std::vector<TreeContact>& contacts) {
  build_rows(step_s, contacts);
  factor();
  schur();
  solve_lcp();
  distribute(contacts);
}

void TreeStepper::build_rows(double h, const std::vector<TreeContact>& contacts) {
  const double fps = 1.0 / h;
  dVector3 gravity;
  dWorldGetGravity(world_, gravity);
  const Eigen::Vector3d g = vec(gravity);
  const double erp = dWorldGetERP(world_), cfm = dWorldGetCFM(world_);
  const double max_vel = dWorldGetContactMaxCorrectingVel(world_);
  const double min_depth = dWorldGetContactSurfaceLayer(world_);

  for (Body& b : bodies_) {
    b.p = vec(dBodyGetPosition(b.id));
    b.R = rotation(dBodyGetRotation(b.id));
    b.v.head<3>() = vec(dBodyGetLinearVel(b.id));
    b.v.tail<3>() = vec(dBodyGetAngularVel(b.id));
    const Eigen::Matrix3d I = b.R * b.I_body * b.R.transpose();
    b.I_inv_world = b.R * b.I_body_inv * b.R.transpose();
    b.fe.head<3>() = vec(dBodyGetForce(b.id)) + b.mass * g;
    Eigen::Vector3d torque = vec(dBodyGetTorque(b.id));
    // ODE's implicit gyroscopic torque (Lacoursiere 2006), as dWorldStep computes it.
    const Eigen::Vector3d L = I * b.v.tail<3>();
    const Eigen::Matrix3d Itild = I - h * cross_matrix(L);
    const double det = Itild.determinant();
    if (det != 0.0) {
      const Eigen::Matrix3d T = I * Itild.inverse() - Eigen::Matrix3d::Identity();
      torque += T * (L * fps);
    }
    b.fe.tail<3>() = torque;
  }

  rows_.clear();
  for (std::size_t k = 0; k < hinges_.size(); ++k) {
    Hinge& hg = hinges_[k];
    Body& b1 = bodies_[static_cast<std::size_t>(hg.body1)];
    Body& b2 = bodies_[static_cast<std::size_t>(hg.body2)];
    const Eigen::Vector3d a1 = b1.R * hg.anchor1, a2 = b2.R * hg.anchor2;
    const Eigen::Vector3d ax1 = b1.R * hg.axis1, ax2 = b2.R * hg.axis2;
    hg.J1.setZero();
    hg.J2.setZero();
    Vec6 c = Vec6::Zero();
    hg.cfm_h.setConstant(cfm * fps);
    // Ball and socket: the anchor's velocity on body 1 equals that on body 2.
    hg.J1.block<3, 3>(0, 0).setIdentity();
    hg.J1.block<3, 3>(0, 3) = -cross_matrix(a1);
    hg.J2.block<3, 3>(0, 0) = -Eigen::Matrix3d::Identity();
    hg.J2.block<3, 3>(0, 3) = cross_matrix(a2);
    c.head<3>() = fps * erp * (a2 + b2.p - a1 - b1.p);
    // The axes aligned: no relative rotation about two directions across the axis.
    Eigen::Vector3d p, q;
    plane_space(ax1, p, q);
    hg.J1.block<1, 3>(3, 3) = p.transpose();
    hg.J2.block<1, 3>(3, 3) = -p.transpose();
    hg.J1.block<1, 3>(4, 3) = q.transpose();
    hg.J2.block<1, 3>(4, 3) = -q.transpose();
    const Eigen::Vector3d mis = ax1.cross(ax2);
    c(3) = fps * erp * mis.dot(p);
    c(4) = fps * erp * mis.dot(q);
    // The motor and the limit (ODE's dxJointLimitMotor::addLimot, rotational).
    const double vel = dJointGetHingeParam(hg.id, dParamVel);
    const double fmax = dJointGetHingeParam(hg.id, dParamFMax);
    const double lostop = dJointGetHingeParam(hg.id, dParamLoStop);
    const double histop = dJointGetHingeParam(hg.id, dParamHiStop);
    int limit = 0;
    double limit_err = 0.0;
    if ((lostop >= -M_PI || histop <= M_PI) && lostop <= histop) {
      const double angle = dJointGetHingeAngle(hg.id);
      if (angle <= lostop) {
        limit = 1;
        limit_err = angle - lostop;
      } else if (angle >= histop) {
        limit = 2;
        limit_err = angle - histop;
      }
    }
    bool powered = fmax > 0.0;
    hg.bounded_row = -1;
    bool sixth = false;
    if (powered || limit != 0) {
      if (limit != 0 && lostop == histop) powered = false;
      double rc = 0.0, cf = cfm, lo = -kInf, hi = kInf;
      if (powered) {
        cf = dJointGetHingeParam(hg.id, dParamCFM);
        if (limit == 0) {
          rc = vel;
          lo = -fmax;
          hi = fmax;
        } else {
          // Powered against a limit: ODE applies the motor's limit torque explicitly.
          double fm = fmax;
          if (vel > 0.0 || (vel == 0.0 && limit == 2)) fm = -fm;
          if ((limit == 1 && vel > 0.0) || (limit == 2 && vel < 0.0)) fm *= dJointGetHingeParam(hg.id, dParamFudgeFactor);
          b2.fe.tail<3>() += fm * ax1;
          b1.fe.tail<3>() -= fm * ax1;
        }
      }
      if (limit != 0) {
        rc = -fps * dJointGetHingeParam(hg.id, dParamStopERP) * limit_err;
        cf = dJointGetHingeParam(hg.id, dParamStopCFM);
        if (lostop == histop) {
          lo = -kInf;
          hi = kInf;
        } else if (limit == 1) {
          lo = 0.0;
          hi = kInf;
        } else {
          lo = -kInf;
          hi = 0.0;
        }
        const double bounce = dJointGetHingeParam(hg.id, dParamBounce);
        if (bounce > 0.0) {
          const double jv = (b1.v.tail<3>() - b2.v.tail<3>()).dot(ax1);
          if (limit == 1 && jv < 0.0) rc = std::max(rc, -bounce * jv);
          if (limit == 2 && jv > 0.0) rc = std::min(rc, -bounce * jv);
        }
      }
      if (lo == -kInf && hi == kInf) {
        hg.J1.block<1, 3>(5, 3) = ax1.transpose();
        hg.J2.block<1, 3>(5, 3) = -ax1.transpose();
        c(5) = rc;
        hg.cfm_h(5) = cf * fps;
        sixth = true;
      } else {
        Row r;
        r.body1 = hg.body1;
        r.body2 = hg.body2;
        r.J1.tail<3>() = ax1;
        r.J2.tail<3>() = -ax1;
        r.b = rc;  // the constraint's c until the body terms are known
        r.cfm_h = cf * fps;
        r.lo = lo;
        r.hi = hi;
        r.hinge = static_cast<int>(k);
        hg.bounded_row = static_cast<int>(rows_.size());
        rows_.push_back(r);
      }
    }
    if (!sixth) hg.cfm_h(5) = 1.0;  // an unused row: decoupled, zero force
    hg.b = c;
  }
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const TreeContact& tc = contacts[k];
    const Body& b = bodies_[static_cast<std::size_t>(tc.body)];
    double depth = tc.geom.depth - min_depth;
    if (depth < 0.0) depth = 0.0;
    const double pushout = fps * tc.soft_erp * depth;
    const Eigen::Vector3d n = vec(tc.geom.normal);
    const Eigen::Vector3d c1 = vec(tc.geom.pos) - b.p;
    Row r;
    r.body1 = tc.body;
    r.contact = static_cast<int>(k);
    r.J1.head<3>() = n;
    r.J1.tail<3>() = c1.cross(n);
    r.b = pushout > max_vel ? max_vel : pushout;
    r.cfm_h = tc.soft_cfm * fps;
    r.lo = 0.0;
    r.hi = kInf;
    const int normal = static_cast<int>(rows_.size());
    rows_.push_back(r);
    if (tc.mu > 0.0) {
      Eigen::Vector3d t1, t2;
      plane_space(n, t1, t2);
      for (const Eigen::Vector3d& t : {t1, t2}) {
        Row f;
        f.body1 = tc.body;
        f.contact = static_cast<int>(k);
        f.J1.head<3>() = t;
        f.J1.tail<3>() = c1.cross(t);
        f.b = 0.0;
        f.cfm_h = cfm * fps;
        f.lo = -tc.mu;
        f.hi = tc.mu;
        f.findex = normal;
        rows_.push_back(f);
      }
    }
  }

  // The right-hand sides: c / h - J (v / h + M^-1 fe), as dWorldStep forms them.
  for (Body& b : bodies_) {
    b.tmp.head<3>() = b.fe.head<3>() / b.mass + b.v.head<3>() * fps;
    b.tmp.tail<3>() = b.I_inv_world * b.fe.tail<3>() + b.v.tail<3>() * fps;
  }
  for (Hinge& hg : hinges_) {
    hg.b = hg.b * fps - hg.J1 * bodies_[static_cast<std::size_t>(hg.body1)].tmp - hg.J2 * bodies_[static_cast<std::size_t>(hg.body2)].tmp;
  }
  for (Row& r : rows_) {
    r.b = r.b * fps - r.J1.dot(bodies_[static_cast<std::size_t>(r.body1)].tmp);
    if (r.body2 >= 0) r.b -= r.J2.dot(bodies_[static_cast<std::size_t>(r.body2)].tmp);
  }
}

void TreeStepper::factor() {
  const int nb = static_cast<int>(bodies_.size());
  for (int n = 0; n < static_cast<int>(order_.size()); ++n) {
    Mat6& D = D_[static_cast<std::size_t>(n)];
    D.setZero();
    if (n < nb) {
      const Body& b = bodies_[static_cast<std::size_t>(n)];
      D.block<3, 3>(0, 0).diagonal().setConstant(b.mass);
      D.block<3, 3>(3, 3) = b.R * b.I_body * b.R.transpose();
      const int ph = parent_[static_cast<std::size_t>(n)];
      if (ph >= 0) C_[static_cast<std::size_t>(n)] = hinges_[static_cast<std::size_t>(ph - nb)].J2.transpose();
    } else {
      const Hinge& hg = hinges_[static_cast<std::size_t>(n - nb)];
      D.diagonal() = -hg.cfm_h;
      C_[static_cast<std::size_t>(n)] = hg.J1;
    }
  }
  for (int n : order_) {
    const std::size_t i = static_cast<std::size_t>(n);
    if (n < nb) {
      Dinv_[i] = D_[i].llt().solve(Mat6::Identity());
    } else {
      Dinv_[i] = -(Mat6(-D_[i]).llt().solve(Mat6::Identity()));
    }
    const int p = parent_[i];
    if (p < 0) continue;
    L_[i] = Dinv_[i] * C_[i];
    D_[static_cast<std::size_t>(p)].noalias() -= C_[i].transpose() * L_[i];
  }
}

void TreeStepper::tree_solve(std::vector<Vec6>& r) const {
  for (int n : order_) {
    const std::size_t i = static_cast<std::size_t>(n);
    const Vec6 z = Dinv_[i] * r[i];
    r[i] = z;
    const int p = parent_[i];
    if (p >= 0) r[static_cast<std::size_t>(p)].noalias() -= C_[i].transpose() * z;
  }
  for (auto it = order_.rbegin(); it != order_.rend(); ++it) {
    const std::size_t i = static_cast<std::size_t>(*it);
    const int p = parent_[i];
    if (p >= 0) r[i].noalias() -= L_[i] * r[static_cast<std::size_t>(p)];
  }
}

void TreeStepper::schur() {
  const std::size_t nb = bodies_.size();
  const int m = static_cast<int>(rows_.size());
  S_.setZero(m, m);
  bB_.resize(m);
  lambdaB_.setZero(m);
  if (m == 0) return;
  // b' = b_B - A_BU A_UU^-1 b_U: the bodies' response to the unbounded rows alone.
  for (std::size_t n = 0; n < rhs_.size(); ++n) rhs_[n] = n < nb ? Vec6::Zero() : Vec6(-hinges_[n - nb].b);
  tree_solve(rhs_);
  for (int k = 0; k < m; ++k) {
    const Row& r = rows_[static_cast<std::size_t>(k)];
    double v = r.b + r.J1.dot(rhs_[static_cast<std::size_t>(r.body1)]);
    if (r.body2 >= 0) v += r.J2.dot(rhs_[static_cast<std::size_t>(r.body2)]);
    bB_(k) = v;
  }
  // The constrained inverse mass at the bodies with contacts: six solves per body.
  for (int b : contact_bodies_) contact_body_slot_[static_cast<std::size_t>(b)] = -1;
  contact_bodies_.clear();
  for (const Row& r : rows_) {
    if (r.contact < 0 || contact_body_slot_[static_cast<std::size_t>(r.body1)] >= 0) continue;
    contact_body_slot_[static_cast<std::size_t>(r.body1)] = static_cast<int>(contact_bodies_.size());
    contact_bodies_.push_back(r.body1);
  }
  if (unit_solutions_.size() < contact_bodies_.size()) unit_solutions_.resize(contact_bodies_.size());
  for (std::size_t s = 0; s < contact_bodies_.size(); ++s) {
    std::vector<Vec6>& U = unit_solutions_[s];
    U.resize(6 * nb);
    for (int e = 0; e < 6; ++e) {
      for (Vec6& v : rhs_) v.setZero();
      rhs_[static_cast<std::size_t>(contact_bodies_[s])](e) = 1.0;
      tree_solve(rhs_);
      std::copy(rhs_.begin(), rhs_.begin() + static_cast<long>(nb), U.begin() + static_cast<long>(static_cast<std::size_t>(e) * nb));
    }
  }
  const std::size_t nc = contact_bodies_.size();
  std::vector<Vec6>& u = contact_row_response_;
  u.resize(nc);
  for (int l = 0; l < m; ++l) {
    const Row& rl = rows_[static_cast<std::size_t>(l)];
    if (rl.contact < 0) continue;
    const std::vector<Vec6>& U = unit_solutions_[static_cast<std::size_t>(contact_body_slot_[static_cast<std::size_t>(rl.body1)])];
    for (std::size_t a = 0; a < nc; ++a) {
      Vec6 acc = Vec6::Zero();
      for (int e = 0; e < 6; ++e) acc += rl.J1(e) * U[static_cast<std::size_t>(e) * nb + static_cast<std::size_t>(contact_bodies_[a])];
      u[a] = acc;
    }
    for (int k = 0; k < m; ++k) {
      const Row& rk = rows_[static_cast<std::size_t>(k)];
      if (rk.contact < 0) continue;
      S_(k, l) = rk.J1.dot(u[static_cast<std::size_t>(contact_body_slot_[static_cast<std::size_t>(rk.body1)])]);
    }
  }
  // Each bounded hinge row: one solve with its own force.
  for (int l = 0; l < m; ++l) {
    const Row& rl = rows_[static_cast<std::size_t>(l)];
    if (rl.contact >= 0) continue;
    for (Vec6& v : rhs_) v.setZero();
    rhs_[static_cast<std::size_t>(rl.body1)] = rl.J1;
    rhs_[static_cast<std::size_t>(rl.body2)] += rl.J2;
    tree_solve(rhs_);
    for (int k = 0; k < m; ++k) {
      const Row& rk = rows_[static_cast<std::size_t>(k)];
      double v = rk.J1.dot(rhs_[static_cast<std::size_t>(rk.body1)]);
      if (rk.body2 >= 0) v += rk.J2.dot(rhs_[static_cast<std::size_t>(rk.body2)]);
      S_(k, l) = v;
      if (rk.contact >= 0) S_(l, k) = v;
    }
  }
  for (int k = 0; k < m; ++k) S_(k, k) += rows_[static_cast<std::size_t>(k)].cfm_h;
}

void TreeStepper::solve_lcp() {
  const int m = static_cast<int>(rows_.size());
  last_passes_ = 0;
  lambdaB_.setZero(m);
  if (m == 0) return;
  // The guess: the last step's states and forces when its rows were the same kinds.
  kind_.resize(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) {
    const Row& r = rows_[static_cast<std::size_t>(i)];
    kind_[static_cast<std::size_t>(i)] = r.contact >= 0 ? 4 * r.body1 + (r.findex < 0 ? 0 : 1) : -1 - r.hinge;
  }
  const bool warm = kind_ == previous_kind_;
  fixed_lo_.resize(static_cast<std::size_t>(m));
  fixed_hi_.resize(static_cast<std::size_t>(m));
  if (warm) {
    state_ = previous_state_;
    lambdaB_ = previous_lambda_;
  } else {
    state_.assign(static_cast<std::size_t>(m), kFree);
  }
  const auto bound_friction_by = [&](bool zero) {
    for (int i = 0; i < m; ++i) {
      const Row& r = rows_[static_cast<std::size_t>(i)];
      const double n = r.findex < 0 || zero ? 0.0 : std::fabs(lambdaB_(r.findex));
      fixed_lo_[static_cast<std::size_t>(i)] = r.findex < 0 ? r.lo : r.lo * n;
      fixed_hi_[static_cast<std::size_t>(i)] = r.findex < 0 ? r.hi : r.hi * n;
    }
  };
  bool settled = false;
  if (friction_ == Friction::kFirstNormalForces) {
    // ODE's Dantzig solver: the rows without friction first (the friction rows at zero), then
    // each friction row bounded by mu times its normal's force from that solve, fixed.
    std::vector<int>& guess = guess_;
    guess = state_;
    bound_friction_by(true);
    settled = active_set(kFixedPasses);
    if (settled) {
      bound_friction_by(false);
      for (int i = 0; i < m; ++i) {
        if (rows_[static_cast<std::size_t>(i)].findex >= 0) state_[static_cast<std::size_t>(i)] = guess[static_cast<std::size_t>(i)];
      }
      settled = active_set(kFixedPasses);
    }
  } else {
    // Friction bounded by mu times the normal forces of the solve before (the first time, of
    // the last step's, or of none) until the held rows are found, then solved with the held
    // friction rows coupled to their normal forces: a box LCP with constant bounds per round,
    // which always has a solution.
    bound_friction_by(!warm);
    settled = active_set(kFixedPasses);
    for (int round = 0; settled; ++round) {
      if (coupled_solution()) break;
      double change = 0.0, scale = 1.0;
      for (int i = 0; i < m; ++i) {
        const Row& r = rows_[static_cast<std::size_t>(i)];
        if (r.findex < 0) continue;
        const double hi = r.hi * std::fabs(lambdaB_(r.findex));
        change = std::max(change, std::fabs(hi - fixed_hi_[static_cast<std::size_t>(i)]));
        scale = std::max(scale, hi);
      }
      bound_friction_by(false);
      if (change <= 1e-9 * scale) break;
      if (round == kFrictionRounds) {
        ++unsettled_friction_;
        break;
      }
      settled = active_set(kFixedPasses);
    }
  }
  if (!settled) {
    // Projected Gauss-Seidel from the last pass.
    ++fallbacks_;
    if (!lambdaB_.allFinite()) lambdaB_.setZero();
    for (int sweep = 0; sweep < kFallbackSweeps; ++sweep) {
      for (int i = 0; i < m; ++i) {
        const Row& r = rows_[static_cast<std::size_t>(i)];
        double lo = r.lo, hi = r.hi;
        if (r.findex >= 0) {
          lo *= std::fabs(lambdaB_(r.findex));
          hi *= std::fabs(lambdaB_(r.findex));
        }
        const double li = lambdaB_(i) + (bB_(i) - S_.row(i).dot(lambdaB_)) / S_(i, i);
        lambdaB_(i) = std::clamp(li, lo, hi);
      }
    }
  }
  previous_kind_ = kind_;
  previous_state_ = state_;
  previous_lambda_ = lambdaB_;
}

double TreeStepper::held_friction_factor(int i) const {
  const Row& r = rows_[static_cast<std::size_t>(i)];
  return state_[static_cast<std::size_t>(i)] == kAtHi ? r.hi : r.lo;
}

int TreeStepper::assemble_free_rows(bool couple_friction) {
  // The free rows' equations S_FF l_F = b_F - S_FH l_H, the held rows at their values (their
  // bounds); with couple_friction, a held friction row at +-mu times its normal's force joins
  // its normal's column when that normal is free.
  const int m = static_cast<int>(rows_.size());
  index_.resize(static_cast<std::size_t>(m));
  int nf = 0;
  for (int i = 0; i < m; ++i) index_[static_cast<std::size_t>(i)] = state_[static_cast<std::size_t>(i)] == kFree ? nf++ : -1;
  K_.setZero(nf, nf);
  k_rhs_.resize(nf);
  for (int i = 0; i < m; ++i) {
    const int a = index_[static_cast<std::size_t>(i)];
    if (a < 0) continue;
    double r = bB_(i);
    for (int j = 0; j < m; ++j) {
      const int c = index_[static_cast<std::size_t>(j)];
      const Row& rj = rows_[static_cast<std::size_t>(j)];
      if (c >= 0) {
        K_(a, c) += S_(i, j);
      } else if (!couple_friction || rj.findex < 0) {
        r -= S_(i, j) * lambdaB_(j);
      } else {
        const double factor = held_friction_factor(j);
        const int n = index_[static_cast<std::size_t>(rj.findex)];
        if (n >= 0) {
          K_(a, n) += S_(i, j) * factor;
        } else {
          r -= S_(i, j) * factor * std::fabs(lambdaB_(rj.findex));
        }
      }
    }
    k_rhs_(a) = r;
  }
  return nf;
}

bool TreeStepper::coupled_solution() {
  // The held friction rows at +-mu times their normal's force (not a fixed bound): with the
  // rows' states from the last box LCP, one linear system; its solution is the LCP's with the
  // friction coupled to the normal forces if every row then keeps its state's conditions.
  const int m = static_cast<int>(rows_.size());
  const auto coupled = [&](int i) { return rows_[static_cast<std::size_t>(i)].findex >= 0; };
  const int nf = assemble_free_rows(true);
  if (nf == 0) return true;
  k_x_ = K_.partialPivLu().solve(k_rhs_);
  if (!k_x_.allFinite()) return false;
  trial_ = lambdaB_;
  for (int i = 0; i < m; ++i) {
    const int a = index_[static_cast<std::size_t>(i)];
    if (a >= 0) trial_(i) = k_x_(a);
  }
  for (int i = 0; i < m; ++i) {
    if (index_[static_cast<std::size_t>(i)] < 0 && coupled(i)) {
      trial_(i) = held_friction_factor(i) * std::fabs(trial_(rows_[static_cast<std::size_t>(i)].findex));
    }
  }
  w_.noalias() = S_ * trial_ - bB_;
  const double tol_lambda = 1e-9 * (1.0 + trial_.cwiseAbs().maxCoeff());
  const double tol_w = 1e-9 * (1.0 + bB_.cwiseAbs().maxCoeff());
  for (int i = 0; i < m; ++i) {
    const Row& r = rows_[static_cast<std::size_t>(i)];
    const double n = r.findex >= 0 ? std::fabs(trial_(r.findex)) : 1.0;
    const double lo = r.lo * n, hi = r.hi * n;
    const int st = state_[static_cast<std::size_t>(i)];
    if (st == kFree && (trial_(i) < lo - tol_lambda || trial_(i) > hi + tol_lambda)) return false;
    if (lo == hi) continue;
    if (st == kAtLo && w_(i) < -tol_w) return false;
    if (st == kAtHi && w_(i) > tol_w) return false;
  }
  lambdaB_ = trial_;
  return true;
}

bool TreeStepper::active_set(int max_passes) {
  // The primal active-set method for the box QP  min 1/2 l'Sl - b'l, lo <= l <= hi  (its
  // optimality conditions are this LCP): from a point inside the box, step to the minimiser over
  // the rows not held at a bound, stopping at the first bound in the way (that row is then
  // held); at the minimiser, let go the held row whose multiplier has the wrong sign, or stop.
  const int m = static_cast<int>(rows_.size());
  const auto lo = [&](int i) { return fixed_lo_[static_cast<std::size_t>(i)]; };
  const auto hi = [&](int i) { return fixed_hi_[static_cast<std::size_t>(i)]; };
  index_.resize(static_cast<std::size_t>(m));
  w_.resize(m);
  // Start inside the box, holding the rows the guess holds (at finite bounds only).
  for (int i = 0; i < m; ++i) {
    int& st = state_[static_cast<std::size_t>(i)];
    if (lo(i) == hi(i)) st = kAtLo;
    if (st == kAtLo && !std::isfinite(lo(i))) st = kFree;
    if (st == kAtHi && !std::isfinite(hi(i))) st = kFree;
    double& l = lambdaB_(i);
    if (!std::isfinite(l)) l = 0.0;
    l = st == kAtLo ? lo(i) : st == kAtHi ? hi(i) : std::clamp(l, lo(i), hi(i));
  }
  const double tol_w = 1e-9 * (1.0 + bB_.cwiseAbs().maxCoeff());
  for (int pass = 1; pass <= max_passes; ++pass) {
    ++last_passes_;
    const int nf = assemble_free_rows(false);
    if (nf > 0) {
      k_x_ = K_.llt().solve(k_rhs_);
      if (!k_x_.allFinite()) return false;
    }
    // Step towards the minimiser, up to the first bound in the way.
    double alpha = 1.0;
    int blocking = -1, blocking_state = kFree;
    for (int i = 0; i < m; ++i) {
      const int a = index_[static_cast<std::size_t>(i)];
      if (a < 0) continue;
      const double p = k_x_(a) - lambdaB_(i);
      if (p < 0.0 && k_x_(a) < lo(i)) {
        const double t = (lo(i) - lambdaB_(i)) / p;
        if (t < alpha) {
          alpha = t;
          blocking = i;
          blocking_state = kAtLo;
        }
      } else if (p > 0.0 && k_x_(a) > hi(i)) {
        const double t = (hi(i) - lambdaB_(i)) / p;
        if (t < alpha) {
          alpha = t;
          blocking = i;
          blocking_state = kAtHi;
        }
      }
    }
    alpha = std::max(alpha, 0.0);
    for (int i = 0; i < m; ++i) {
      const int a = index_[static_cast<std::size_t>(i)];
      if (a >= 0) lambdaB_(i) += alpha * (k_x_(a) - lambdaB_(i));
    }
    if (blocking >= 0) {
      state_[static_cast<std::size_t>(blocking)] = blocking_state;
      lambdaB_(blocking) = blocking_state == kAtLo ? lo(blocking) : hi(blocking);
      continue;
    }
    // At the minimiser: the held row pulling hardest the wrong way is let go.
    w_.noalias() = S_ * lambdaB_ - bB_;
    int release = -1;
    double worst = tol_w;
    for (int i = 0; i < m; ++i) {
      const int st = state_[static_cast<std::size_t>(i)];
      if (st == kFree || lo(i) == hi(i)) continue;
      const double wrong = st == kAtLo ? -w_(i) : w_(i);
      if (wrong > worst) {
        worst = wrong;
        release = i;
      }
    }
    if (release < 0) return true;
    state_[static_cast<std::size_t>(release)] = kFree;
  }
  return false;
}

void TreeStepper::distribute(const std::vector<TreeContact>& contacts) {
  const std::size_t nb = bodies_.size();
  // lambda_U from A_UU lambda_U = b_U - A_UB lambda_B.
  for (Vec6& v : rhs_) v.setZero();
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    const Row& r = rows_[k];
    rhs_[static_cast<std::size_t>(r.body1)] -= r.J1 * lambdaB_(static_cast<long>(k));
    if (r.body2 >= 0) rhs_[static_cast<std::size_t>(r.body2)] -= r.J2 * lambdaB_(static_cast<long>(k));
  }
  for (std::size_t h = 0; h < hinges_.size(); ++h) rhs_[nb + h] = -hinges_[h].b;
  tree_solve(rhs_);
  for (Body& b : bodies_) b.fc.setZero();
  for (std::size_t h = 0; h < hinges_.size(); ++h) {
    Hinge& hg = hinges_[h];
    const Vec6& lambda = rhs_[nb + h];
    Vec6 f1 = hg.J1.transpose() * lambda, f2 = hg.J2.transpose() * lambda;
    if (hg.bounded_row >= 0) {
      const Row& r = rows_[static_cast<std::size_t>(hg.bounded_row)];
      f1 += r.J1 * lambdaB_(hg.bounded_row);
      f2 += r.J2 * lambdaB_(hg.bounded_row);
    }
    bodies_[static_cast<std::size_t>(hg.body1)].fc += f1;
    bodies_[static_cast<std::size_t>(hg.body2)].fc += f2;
    if (hg.feedback != nullptr) {
      for (int i = 0; i < 3; ++i) {
        hg.feedback->f1[i] = f1(i);
        hg.feedback->t1[i] = f1(3 + i);
        hg.feedback->f2[i] = f2(i);
        hg.feedback->t2[i] = f2(3 + i);
      }
    }
  }
  for (const TreeContact& c : contacts) {
    if (c.feedback == nullptr) continue;
    for (int i = 0; i < 3; ++i) c.feedback->f1[i] = c.feedback->t1[i] = c.feedback->f2[i] = c.feedback->t2[i] = 0.0;
  }
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    const Row& r = rows_[k];
    if (r.contact < 0) continue;
    const Vec6 f = r.J1 * lambdaB_(static_cast<long>(k));
    bodies_[static_cast<std::size_t>(r.body1)].fc += f;
    dJointFeedback* fb = contacts[static_cast<std::size_t>(r.contact)].feedback;
    if (fb == nullptr) continue;
    for (int i = 0; i < 3; ++i) {
      fb->f1[i] += f(i);
      fb->t1[i] += f(3 + i);
    }
  }
}

void TreeStepper::integrate(double h) {
  for (Body& b : bodies_) {
    const Eigen::Vector3d v = b.v.head<3>() + (b.fe.head<3>() + b.fc.head<3>()) * (h / b.mass);
    const Eigen::Vector3d w = b.v.tail<3>() + b.I_inv_world * ((b.fe.tail<3>() + b.fc.tail<3>()) * h);
    dBodySetLinearVel(b.id, v.x(), v.y(), v.z());
    dBodySetAngularVel(b.id, w.x(), w.y(), w.z());
    const Eigen::Vector3d p = b.p + h * v;
    dBodySetPosition(b.id, p.x(), p.y(), p.z());
    const dReal* q0 = dBodyGetQuaternion(b.id);
    dQuaternion q = {q0[0], q0[1], q0[2], q0[3]}, dq;
    const dVector3 wv = {w.x(), w.y(), w.z(), 0};
    dDQfromW(dq, wv, q);
    for (int j = 0; j < 4; ++j) q[j] += h * dq[j];
    dBodySetQuaternion(b.id, q);  // normalises, as dWorldStep does
    dBodySetForce(b.id, 0, 0, 0);
    dBodySetTorque(b.id, 0, 0, 0);
  }
}

}  // namespace biped::sim
