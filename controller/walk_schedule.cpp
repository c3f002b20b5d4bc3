#include "controller/walk_schedule.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "robot/sensor_frame.h"

namespace biped::controller {

int to_ticks(double seconds) { return static_cast<int>(std::lround(seconds / kControlPeriod_s)); }

Eigen::Vector2d ZmpAnchor::point(int foot, const Eigen::Vector3d& sole_m) const {
  const Eigen::Vector3d& a = ankle_in_sole_m[static_cast<std::size_t>(foot)];
  const double inward = foot == kRight ? inward_offset_m : -inward_offset_m;
  return Eigen::Vector2d(sole_m.x() + a.x() + forward_offset_m, sole_m.y() + a.y() + inward);
}

void WalkSchedule::build(const WalkPlanParams& walk, double first_shift_s, double final_shift_s,
                         const std::array<Eigen::Vector3d, 2>& feet,
                         const std::array<Eigen::Vector3d, 2>& ankle_in_sole_m) {
  constexpr int kEndless = std::numeric_limits<int>::max() / 2;
  footprints_.clear();
  footprints_.reserve(static_cast<std::size_t>(walk.steps) + 4);
  footprints_.push_back({kRight, feet[kRight]});
  footprints_.push_back({kLeft, feet[kLeft]});
  phases_.clear();
  phases_.reserve(2 * static_cast<std::size_t>(walk.steps) + 8);
  index_ = 0;
  tick_in_phase_ = 0;
  start_tick_ = 0;
  if (!walk.enabled || walk.steps == 0) {
    phases_.push_back({WalkPhase::kStand, kEndless, -1, -1});
    return;
  }
  const double mid_y = 0.5 * (feet[kRight].y() + feet[kLeft].y());
  std::array<double, 2> lateral{};  // sole centre y of each foot for the requested width
  for (int f = 0; f < 2; ++f) {
    const double side = f == kRight ? -1.0 : 1.0;
    lateral[static_cast<std::size_t>(f)] = mid_y + side * 0.5 * walk.step_width_m - ankle_in_sole_m[static_cast<std::size_t>(f)].y();
  }
  double x = feet[kRight].x();
  int foot = walk.first_swing_foot;
  for (int k = 0; k < walk.steps; ++k) {
    const std::size_t li = std::min(static_cast<std::size_t>(k), walk.step_lengths_m.size() - 1);
    x += walk.step_lengths_m[li];
    footprints_.push_back({foot, Eigen::Vector3d(x, lateral[static_cast<std::size_t>(foot)], 0.0)});
    foot = 1 - foot;
  }
  // The closing step brings the trailing foot beside the leading one.
  footprints_.push_back({foot, Eigen::Vector3d(x, lateral[static_cast<std::size_t>(foot)], 0.0)});

  phases_.push_back({WalkPhase::kStand, std::max(1, to_ticks(walk.start_s)), -1, -1});
  phases_.push_back({WalkPhase::kDoubleSupport, to_ticks(first_shift_s), -1, -1});
  for (std::size_t i = 2; i < footprints_.size(); ++i) {
    phases_.push_back({WalkPhase::kSingleSupport, to_ticks(walk.single_support_s), footprints_[i].foot, static_cast<int>(i)});
    const bool last = i + 1 == footprints_.size();
    phases_.push_back({WalkPhase::kDoubleSupport, last ? to_ticks(final_shift_s) : std::max(1, to_ticks(walk.double_support_s)), -1, -1});
  }
  phases_.push_back({WalkPhase::kStand, kEndless, -1, -1});
}

void WalkSchedule::enter_next(std::uint64_t tick) {
  ++index_;
  tick_in_phase_ = 0;
  start_tick_ = static_cast<int>(tick);
  if (current().type == WalkPhase::kSingleSupport) planned_ss_ticks_ = current().ticks;
}

double WalkSchedule::phase_start_s() const { return start_tick_ * kControlPeriod_s; }
double WalkSchedule::phase_end_s() const { return (start_tick_ + current().ticks) * kControlPeriod_s; }
double WalkSchedule::planned_landing_s() const { return (start_tick_ + planned_ss_ticks_) * kControlPeriod_s; }

void WalkSchedule::delay_landing(int ticks) {
  phases_[index_].ticks += ticks;
  planned_ss_ticks_ += ticks;
}

void WalkSchedule::end_single_support(double now_s, const SupportTimingParams& timing) {
  const double t_land = planned_landing_s();
  WalkPhaseSpec& cur = phases_[index_];
  const int ss_ticks = cur.ticks;  // as extended so far
  cur.ticks = tick_in_phase_ + 1;
  if (index_ + 1 >= phases_.size()) return;
  WalkPhaseSpec& next = phases_[index_ + 1];
  const bool regular_ds = next.type == WalkPhase::kDoubleSupport && index_ + 2 < phases_.size() &&
                          phases_[index_ + 2].type == WalkPhase::kSingleSupport;
  if (!regular_ds) return;
  const SupportTiming st{ss_ticks * kControlPeriod_s, (start_tick_ + ss_ticks) * kControlPeriod_s, next.ticks * kControlPeriod_s, t_land};
  next.ticks = to_ticks(update_support_timing(st, now_s, now_s, timing).timing.next_double_support_s);
}

void WalkSchedule::shift_following_footprints(const Eigen::Vector2d& delta_xy) {
  for (std::size_t k = static_cast<std::size_t>(current().footprint) + 1; k < footprints_.size(); ++k) {
    footprints_[k].sole_m.head<2>() += delta_xy;
  }
}

double WalkSchedule::planned_distance_m() const {
  if (footprints_.size() < 2) return 0.0;
  const Footprint& a = footprints_[footprints_.size() - 1];
  const Footprint& b = footprints_[footprints_.size() - 2];
  return 0.5 * (a.sole_m.x() + b.sole_m.x()) - 0.5 * (footprints_[0].sole_m.x() + footprints_[1].sole_m.x());
}

void WalkSchedule::zmp_plan(const std::array<Eigen::Vector3d, 2>& feet, const ZmpAnchor& anchor, int lookahead_steps,
                            double final_shift_s, ZmpPhasePlan& plan) const {
  plan.phase_count = 0;
  plan.elapsed_in_first_phase_s = tick_in_phase_ * kControlPeriod_s;
  std::array<Eigen::Vector3d, 2> pos = feet;
  auto zmp_of = [&](int lifted) {  // lifted: the foot in the air, -1 for both on the ground
    if (lifted < 0) return Eigen::Vector2d(0.5 * (anchor.point(kRight, pos[kRight]) + anchor.point(kLeft, pos[kLeft])));
    return lifted == kLeft ? anchor.point(kRight, pos[kRight]) : anchor.point(kLeft, pos[kLeft]);
  };
  int singles = 0;
  Eigen::Vector2d last_zmp = zmp_of(swing_foot());
  bool reached_end = false;
  for (std::size_t i = index_; i < phases_.size(); ++i) {
    const WalkPhaseSpec& ph = phases_[i];
    if (ph.type == WalkPhase::kStand && i + 1 == phases_.size()) {
      reached_end = true;
      break;
    }
    if (plan.phase_count + 2 >= kMaxZmpPhases) break;
    ZmpPhase z;
    z.duration_s = ph.ticks * kControlPeriod_s;
    if (ph.type == WalkPhase::kSingleSupport) {
      if (singles == lookahead_steps) break;
      ++singles;
      z.zmp_start_m = z.zmp_end_m = zmp_of(ph.swing_foot);
      plan.push(z);
      last_zmp = z.zmp_end_m;
      pos[static_cast<std::size_t>(ph.swing_foot)] = footprints_[static_cast<std::size_t>(ph.footprint)].sole_m;
      continue;
    }
    // Double support or the initial stand: the ZMP moves to where the next phase needs it.
    z.zmp_start_m = last_zmp;
    const bool single_next = i + 1 < phases_.size() && phases_[i + 1].type == WalkPhase::kSingleSupport;
    z.zmp_end_m = zmp_of(single_next ? phases_[i + 1].swing_foot : -1);
    plan.push(z);
    last_zmp = z.zmp_end_m;
  }
  if (!reached_end) {
    // Terminal condition after the look-ahead: come to rest between the feet.
    ZmpPhase z;
    z.duration_s = final_shift_s;
    z.zmp_start_m = last_zmp;
    z.zmp_end_m = zmp_of(-1);
    plan.push(z);
    last_zmp = z.zmp_end_m;
  }
  plan.final_zmp_m = last_zmp;
}

std::array<double, 2> WalkSchedule::coming_support_durations_s() const {
  double ss = 0.0, ds = 0.0;
  for (std::size_t i = index_; i < phases_.size(); ++i) {
    if (ss == 0.0 && phases_[i].type == WalkPhase::kSingleSupport) ss = phases_[i].ticks * kControlPeriod_s;
    if (ss != 0.0 && phases_[i].type == WalkPhase::kDoubleSupport) {
      ds = phases_[i].ticks * kControlPeriod_s;
      break;
    }
  }
  return {ss, ds};
}

}  // namespace biped::controller
