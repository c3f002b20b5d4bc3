#include "controller/contact_detector.h"

#include <cassert>
#include <cmath>
#include <sstream>
#include <string>

#include "base/input_error.h"

namespace biped::controller {
namespace {

constexpr int kTickCountCap = 1 << 30;

void check_range(const char* owner, const char* field, double value, double lo, double hi) {
  if (value >= lo && value <= hi) return;
  std::ostringstream msg;
  msg << owner << "." << field << " = " << value << " is outside the allowed range [" << lo << ", " << hi << "]";
  throw InputError(msg.str());
}

void check_release_below(const char* owner, const char* release_field, double release, const char* detect_field,
                         double detect) {
  if (release <= detect) return;
  std::ostringstream msg;
  msg << owner << "." << release_field << " = " << release << " must not exceed " << detect_field << " = "
      << detect;
  throw InputError(msg.str());
}

const ContactDetectorParams& validated(const ContactDetectorParams& params) {
  params.validate();
  return params;
}

HysteresisParams horizontal_params(const ContactDetectorParams& p) {
  return HysteresisParams{p.horizontal_detect_m, p.horizontal_release_m, p.horizontal_detect_ticks,
                          p.horizontal_release_ticks, p.min_hold_ticks};
}

HysteresisParams vertical_params(const ContactDetectorParams& p) {
  return HysteresisParams{p.vertical_detect_n, p.vertical_release_n, p.vertical_detect_ticks,
                          p.vertical_release_ticks, p.min_hold_ticks};
}

}  // namespace

void HysteresisParams::validate(const char* owner) const {
  check_range(owner, "detect_threshold", detect_threshold, -1e12, 1e12);
  check_range(owner, "release_threshold", release_threshold, -1e12, 1e12);
  check_release_below(owner, "release_threshold", release_threshold, "detect_threshold", detect_threshold);
  check_range(owner, "detect_ticks", detect_ticks, 1, 100000);
  check_range(owner, "release_ticks", release_ticks, 1, 100000);
  check_range(owner, "min_hold_ticks", min_hold_ticks, 0, 100000);
}

HysteresisSwitch::HysteresisSwitch(const HysteresisParams& params) : params_(params) {
  assert(params.release_threshold <= params.detect_threshold && params.detect_ticks >= 1 &&
         params.release_ticks >= 1 && params.min_hold_ticks >= 0);
  reset(false);
}

void HysteresisSwitch::reset(bool active) {
  active_ = active;
  confirm_count_ = 0;
  ticks_in_state_ = kTickCountCap;
}

SwitchChange HysteresisSwitch::step(double value) {
  if (ticks_in_state_ < kTickCountCap) ++ticks_in_state_;
  const bool toward_change = active_ ? value < params_.release_threshold : value >= params_.detect_threshold;
  confirm_count_ = toward_change ? confirm_count_ + 1 : 0;
  if (confirm_count_ > kTickCountCap) confirm_count_ = kTickCountCap;
  const int needed = active_ ? params_.release_ticks : params_.detect_ticks;
  if (confirm_count_ >= needed && ticks_in_state_ >= params_.min_hold_ticks) {
    active_ = !active_;
    confirm_count_ = 0;
    ticks_in_state_ = 0;
    return active_ ? SwitchChange::kDetected : SwitchChange::kReleased;
  }
  return SwitchChange::kNone;
}

// ---------------------------------------------------------------------------------------------

void ContactDetectorParams::validate() const {
  const char* o = "ContactDetectorParams";
  check_range(o, "horizontal_detect_m", horizontal_detect_m, 1e-6, 0.5);
  check_range(o, "horizontal_release_m", horizontal_release_m, 0.0, 0.5);
  check_release_below(o, "horizontal_release_m", horizontal_release_m, "horizontal_detect_m", horizontal_detect_m);
  check_range(o, "horizontal_detect_ticks", horizontal_detect_ticks, 1, 1000);
  check_range(o, "horizontal_release_ticks", horizontal_release_ticks, 1, 1000);
  check_range(o, "vertical_detect_n", vertical_detect_n, 0.1, 1e5);
  check_range(o, "vertical_release_n", vertical_release_n, -1e5, 1e5);
  check_release_below(o, "vertical_release_n", vertical_release_n, "vertical_detect_n", vertical_detect_n);
  check_range(o, "vertical_detect_ticks", vertical_detect_ticks, 1, 1000);
  check_range(o, "vertical_release_ticks", vertical_release_ticks, 1, 1000);
  check_range(o, "min_hold_ticks", min_hold_ticks, 0, 1000);
}

ContactDetector::ContactDetector(const ContactDetectorParams& params)
    : horizontal_{HysteresisSwitch(horizontal_params(validated(params))),
                  HysteresisSwitch(horizontal_params(params))},
      vertical_(vertical_params(params)) {}

ContactEvents ContactDetector::step(const Eigen::Vector2d& horizontal_displacement_m, double vertical_force_n) {
  ContactEvents out;
  for (int i = 0; i < 2; ++i) {
    const double x = horizontal_displacement_m[i];
    const SwitchChange change = horizontal_[i].step(std::abs(x));
    if (change != SwitchChange::kNone) {
      out.event[out.count++] = ContactEvent{static_cast<ContactAxis>(i),
                                            change == SwitchChange::kDetected ? ContactEventKind::kDetected
                                                                              : ContactEventKind::kReleased,
                                            x};
    }
  }
  const SwitchChange change = vertical_.step(vertical_force_n);
  if (change != SwitchChange::kNone) {
    out.event[out.count++] = ContactEvent{
        ContactAxis::kZ, change == SwitchChange::kDetected ? ContactEventKind::kDetected : ContactEventKind::kReleased,
        vertical_force_n};
  }
  return out;
}

void ContactDetector::reset(bool vertical_contact) {
  horizontal_[0].reset(false);
  horizontal_[1].reset(false);
  vertical_.reset(vertical_contact);
}

}  // namespace biped::controller
