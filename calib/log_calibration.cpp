#include "calib/log_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/config.h"
#include "app/log_input.h"
#include "app/log_schema.h"
#include "app/params.h"
#include "controller/attitude_estimator.h"
#include "controller/kinematics.h"
#include "controller/telemetry.h"
#include "controller/walk_schedule.h"
#include "controller/walking_params.h"
#include "recorder/mcap_reader.h"
#include "recorder/message.h"
#include "base/input_error.h"
#include "robot/robot_model.h"
#include "robot/sensor_frame.h"

namespace biped::calib {
namespace {

using app::decode_message_into;
using app::InChannel;
using app::open_channel;

// What one tick needs of /sensors and /controller.
struct SensorTick {
  std::uint64_t t_ns = 0;
  controller::JointAngles q{};
  std::array<double, 4> attitude_wxyz{};
  std::array<std::array<double, 3>, 2> force_n{};
};
struct ControllerTick {
  std::uint64_t t_ns = 0;
  std::int32_t phase = 0;
  std::int32_t swing_foot = -1;
  std::array<double, 6> contact_state{};
  std::array<double, 6> sole_command_m{};
};

void range(const std::string& key, double v, double lo, double hi) {
  if (std::isfinite(v) && v >= lo && v <= hi) return;
  std::ostringstream os;
  os << key << " = " << v << ": expected a number in [" << lo << ", " << hi << "]";
  throw InputError(os.str());
}

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

std::string list_paths(const std::vector<std::string>& paths) {
  std::string s;
  for (const std::string& p : paths) s += (s.empty() ? "" : ", ") + p;
  return s;
}

}  // namespace

void LogCalibrationOptions::validate() const {
  range("swing_margin_s", swing_margin_s, 0.0, 1.0);
  range("airborne_clearance_m", airborne_clearance_m, 0.0, 0.2);
  range("accel_stencil_ticks", accel_stencil_ticks, 1.0, 20.0);
  fit.validate();
  rule.validate();
}

LogSamples read_swing_samples(const std::string& path, const LogCalibrationOptions& options) {
  options.validate();
  LogSamples out;
  out.path = path;

  recorder::McapReader reader;
  reader.open(path);  // InputError naming the path: missing file, not MCAP

  // ---- the model and the parameters, from the log alone (as replay does) -------------------
  const std::vector<recorder::MetadataRecord> metadata = reader.metadata();
  const recorder::MetadataRecord* md_params = app::find_metadata(metadata, app::MetadataNames::kParams);
  if (md_params == nullptr || md_params->values.empty()) {
    throw InputError(path + ": no '" + std::string(app::MetadataNames::kParams) +
                     "' metadata record: not a biped walk log (the controller parameters are unknown)");
  }
  app::LogParams log_params = app::read_log_params(metadata, path);
  out.warnings = log_params.notes;
  const controller::ControllerParams params = app::bind_controller_params(log_params.params);
  out.current = {params.reactive.vertical_detect_n, params.reactive.vertical_release_n,
                 params.reactive.horizontal_detect_m, params.reactive.horizontal_release_m};
  out.swing_stiffness_n_m = params.reactive.swing_stiffness_n_m;
  out.gravity_m_s2 = params.pattern.gravity_m_s2;

  const RobotModel model = app::robot_model_from_log(reader, path);
  const controller::Kinematics kin(model);
  controller::KinematicsState state = kin.make_state();
  // The F/T-to-sole transform and the foot mass exactly as WalkingController's constructor.
  std::array<Eigen::Matrix3d, 2> R_sole_ft;
  std::array<int, 2> foot_link{};
  for (int f = 0; f < 2; ++f) {
    const Frame& sole = model.frame(f == kRight ? FrameNames::kRightSole : FrameNames::kLeftSole);
    const Frame& ft = model.frame(f == kRight ? FrameNames::kRightAnkleFt : FrameNames::kLeftAnkleFt);
    R_sole_ft[static_cast<std::size_t>(f)] = (sole.X_LF.inverse() * ft.X_LF).linear();
    foot_link[static_cast<std::size_t>(f)] = sole.link;
  }
  out.model_foot_mass_kg = model.links[static_cast<std::size_t>(model.frame(FrameNames::kRightSole).link)].mass_kg;
  const Eigen::Matrix3d R_BI = model.frame(FrameNames::kImu).X_LF.linear();

  // ---- /sensors and /controller, joined by log time -----------------------------------------
  const recorder::MessageSpec spec_sensors = app::sensors_spec(), spec_tel = app::telemetry_spec();
  const InChannel in_sensors = open_channel(reader, path, app::Topics::kSensors, &spec_sensors, true);
  const InChannel in_tel = open_channel(reader, path, app::Topics::kController, &spec_tel, true);
  std::vector<SensorTick> sensors;
  std::vector<ControllerTick> tel;
  SensorFrame frame{};
  controller::Telemetry tm{};
  // The waist attitude from the logged gyro and accelerometer (the controller's filter): the
  // calibration reads no simulator truth.
  controller::AttitudeEstimatorParams attitude_params = params.attitude;
  controller::AttitudeEstimator attitude(attitude_params, kControlPeriod_s, params.pattern.gravity_m_s2);
  bool attitude_started = false;
  std::vector<recorder::MessageView> batch;
  while (reader.next_batch_views(&batch)) {
    for (const recorder::MessageView& m : batch) {
      if (m.channel_id == in_sensors.info->id) {
        decode_message_into(in_sensors, m, app::visit_sensors, path, frame);
        SensorTick s;
        s.t_ns = m.log_time_ns;
        s.q = frame.q_rad;
        const Eigen::Vector3d gyro(frame.imu.gyro_rad_s[0], frame.imu.gyro_rad_s[1], frame.imu.gyro_rad_s[2]);
        const Eigen::Vector3d accel(frame.imu.accel_m_s2[0], frame.imu.accel_m_s2[1], frame.imu.accel_m_s2[2]);
        if (!attitude_started) {
          attitude.reset(accel);
          attitude_started = true;
        } else {
          attitude.update(gyro, accel);
        }
        const Eigen::Quaterniond& q = attitude.attitude();
        s.attitude_wxyz = {q.w(), q.x(), q.y(), q.z()};
        for (int f = 0; f < 2; ++f) s.force_n[static_cast<std::size_t>(f)] = frame.ankle_ft[static_cast<std::size_t>(f)].force_n;
        sensors.push_back(s);
      } else if (m.channel_id == in_tel.info->id) {
        decode_message_into(in_tel, m, app::visit_telemetry, path, tm);
        tel.push_back({m.log_time_ns, tm.phase, tm.swing_foot, tm.contact_state, tm.sole_command_m});
      }
    }
  }
  struct Tick {
    const SensorTick* s;
    const ControllerTick* c;
  };
  std::vector<Tick> ticks;
  ticks.reserve(std::min(sensors.size(), tel.size()));
  for (std::size_t i = 0, j = 0; i < sensors.size() && j < tel.size();) {
    if (sensors[i].t_ns < tel[j].t_ns) {
      ++i;
    } else if (tel[j].t_ns < sensors[i].t_ns) {
      ++j;
    } else {
      ticks.push_back({&sensors[i++], &tel[j++]});
    }
  }
  out.ticks = ticks.size();

  // ---- swings -------------------------------------------------------------------------------
  const auto margin_ns = static_cast<std::uint64_t>(std::llround(options.swing_margin_s * 1e9));
  const auto single = static_cast<std::int32_t>(controller::WalkPhase::kSingleSupport);
  std::vector<Eigen::Vector3d> p_rel;   // foot COM relative to the stance sole, world axes
  std::vector<Eigen::Matrix3d> R_WS;
  for (std::size_t b = 0; b < ticks.size();) {
    const ControllerTick& cb = *ticks[b].c;
    if (cb.phase != single || cb.swing_foot < 0 || cb.swing_foot > 1) {
      ++b;
      continue;
    }
    const int f = cb.swing_foot;
    const auto fi = static_cast<std::size_t>(f);
    std::size_t e = b + 1;
    while (e < ticks.size() && ticks[e].c->phase == single && ticks[e].c->swing_foot == f &&
           ticks[e].s->t_ns - ticks[e - 1].s->t_ns == kControlPeriod_ns) {
      ++e;
    }
    // Kinematics of every tick of the swing.
    p_rel.resize(e - b);
    R_WS.resize(e - b);
    for (std::size_t k = b; k < e; ++k) {
      const SensorTick& s = *ticks[k].s;
      const Eigen::Quaterniond q_wi(s.attitude_wxyz[0], s.attitude_wxyz[1], s.attitude_wxyz[2], s.attitude_wxyz[3]);
      Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
      X_WB.linear() = q_wi.normalized().toRotationMatrix() * R_BI.transpose();
      kin.forward(X_WB, s.q, state);
      const int link = foot_link[fi];
      const Eigen::Vector3d com_W = kin.link_pose(state, link) * model.links[static_cast<std::size_t>(link)].com_m;
      p_rel[k - b] = com_W - kin.frame_pose(state, kin.sole_frame(1 - f)).translation();
      R_WS[k - b] = kin.frame_pose(state, kin.sole_frame(f)).linear();
    }
    const double z0 = cb.sole_command_m[3 * fi + 2];
    const std::uint64_t t_first = ticks[b].s->t_ns, t_last = ticks[e - 1].s->t_ns;
    bool used = false;
    const auto h = static_cast<std::size_t>(options.accel_stencil_ticks);
    const double hdt = static_cast<double>(h) * kControlPeriod_s;
    for (std::size_t k = b + h; k + h < e; ++k) {
      const ControllerTick& c = *ticks[k].c;
      const std::uint64_t t = ticks[k].s->t_ns;
      if (t < t_first + margin_ns || t + margin_ns > t_last) continue;
      if (c.contact_state[3 * fi] != 0.0 || c.contact_state[3 * fi + 1] != 0.0 || c.contact_state[3 * fi + 2] != 0.0) continue;
      if (c.sole_command_m[3 * fi + 2] - z0 <= options.airborne_clearance_m) continue;
      const std::size_t i = k - b;
      FootSample smp;
      const std::array<double, 3>& F = ticks[k].s->force_n[fi];
      smp.reading_sole_n = R_sole_ft[fi] * Eigen::Vector3d(F[0], F[1], F[2]);
      smp.R_world_sole = R_WS[i];
      smp.accel_world_m_s2 = (p_rel[i + h] - 2.0 * p_rel[i] + p_rel[i - h]) / (hdt * hdt);
      out.samples[fi].push_back(smp);
      out.time_s[fi].push_back(static_cast<double>(t) * 1e-9);
      used = true;
    }
    if (used) ++out.swings[fi];
    b = e;
  }
  return out;
}

LogCalibration calibrate_from_logs(const std::vector<std::string>& paths, const LogCalibrationOptions& options) {
  options.validate();
  if (paths.empty()) throw InputError("calib: no log given");
  LogCalibration res;
  res.log_paths = paths;
  std::array<std::vector<FootSample>, 2> pooled;
  LogCalibrationOptions opt = options;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    LogSamples s = read_swing_samples(paths[i], options);
    if (s.samples[0].empty() && s.samples[1].empty()) {
      throw InputError(paths[i] + ": no free-swing samples (" + std::to_string(s.ticks) +
                       " ticks, no single support with the swing foot airborne and no contact): not a walk with steps");
    }
    res.warnings.insert(res.warnings.end(), s.warnings.begin(), s.warnings.end());
    if (i == 0) {
      res.current = s.current;
      res.swing_stiffness_n_m = s.swing_stiffness_n_m;
      opt.fit.gravity_m_s2 = s.gravity_m_s2;
      opt.rule.swing_stiffness_n_m = s.swing_stiffness_n_m;
      for (int f = 0; f < 2; ++f) {
        res.feet[static_cast<std::size_t>(f)].foot = f;
        res.feet[static_cast<std::size_t>(f)].model_mass_kg = s.model_foot_mass_kg;
      }
    } else {
      const DetectionThresholds& a = res.current;
      const DetectionThresholds& b = s.current;
      if (a.vertical_detect_n != b.vertical_detect_n || a.vertical_release_n != b.vertical_release_n ||
          a.horizontal_detect_m != b.horizontal_detect_m || a.horizontal_release_m != b.horizontal_release_m ||
          s.swing_stiffness_n_m != res.swing_stiffness_n_m) {
        res.warnings.push_back(paths[i] + ": its detection thresholds or swing stiffness differ from " + paths[0] +
                               "'s; the current values and K_T shown are " + paths[0] + "'s");
      }
      if (s.model_foot_mass_kg != res.feet[0].model_mass_kg) {
        res.warnings.push_back(paths[i] + ": its URDF's sole-link mass (" + fmt("%.4g", s.model_foot_mass_kg) +
                               " kg) differs from " + paths[0] + "'s");
      }
      if (s.gravity_m_s2 != opt.fit.gravity_m_s2) {
        res.warnings.push_back(paths[i] + ": its gravity differs from " + paths[0] + "'s; the first is used");
      }
    }
    for (int f = 0; f < 2; ++f) {
      auto& p = pooled[static_cast<std::size_t>(f)];
      const auto& add = s.samples[static_cast<std::size_t>(f)];
      p.insert(p.end(), add.begin(), add.end());
      res.feet[static_cast<std::size_t>(f)].swings += s.swings[static_cast<std::size_t>(f)];
    }
  }
  for (int f = 0; f < 2; ++f) {
    FootCalibration& fc = res.feet[static_cast<std::size_t>(f)];
    try {
      fc.fit = fit_foot_sensor(pooled[static_cast<std::size_t>(f)], opt.fit);
    } catch (const InputError& e) {
      throw InputError(std::string(foot_name(f)) + " foot of " + list_paths(paths) + ": " + e.what());
    }
    fc.recommended = recommend_thresholds(fc.fit, opt.rule);
  }
  const DetectionThresholds& r = res.feet[0].recommended;
  const DetectionThresholds& l = res.feet[1].recommended;
  res.recommended = {std::max(r.vertical_detect_n, l.vertical_detect_n), std::max(r.vertical_release_n, l.vertical_release_n),
                     std::max(r.horizontal_detect_m, l.horizontal_detect_m),
                     std::max(r.horizontal_release_m, l.horizontal_release_m)};
  return res;
}

std::string format_calibration(const LogCalibration& c) {
  std::ostringstream o;
  char buf[512];
  o << "calibration from " << c.log_paths.size() << " log" << (c.log_paths.size() == 1 ? "" : "s") << ": "
    << list_paths(c.log_paths) << "\n";
  for (const FootCalibration& fc : c.feet) {
    const FootSensorFit& f = fc.fit;
    std::snprintf(buf, sizeof buf, "%s foot: %zu free-swing samples from %d swings (Ceres: %s, %d iterations)\n",
                  foot_name(fc.foot), f.sample_count, fc.swings, f.termination.c_str(), f.iterations);
    o << buf;
    std::snprintf(buf, sizeof buf, "  mass below the sensor  %.4f kg (URDF sole link %.4f kg, %+.1f %%)\n", f.mass_kg,
                  fc.model_mass_kg, fc.model_mass_kg > 0 ? 100.0 * (f.mass_kg / fc.model_mass_kg - 1.0) : 0.0);
    o << buf;
    auto vec = [&](const char* name, const Eigen::Vector3d& v) {
      std::snprintf(buf, sizeof buf, "  %-22s x %8.3f  y %8.3f  z %8.3f N\n", name, v.x(), v.y(), v.z());
      o << buf;
    };
    vec("bias (sole frame)", f.bias_sole_n);
    vec("residual RMS", f.residual_rms_n);
    vec("residual robust spread", f.residual_spread_n);
    vec("residual max |.|", f.residual_max_abs_n);
  }
  std::snprintf(buf, sizeof buf, "thresholds (recommended for both feet; K_T = %.0f N/m):   recommended    current\n",
                c.swing_stiffness_n_m);
  o << buf;
  auto row = [&](const char* name, double rec, double cur, const char* unit) {
    std::snprintf(buf, sizeof buf, "  controller.reactive.%-22s %10.4g %10.4g %s\n", name, rec, cur, unit);
    o << buf;
  };
  row("vertical_detect_n", c.recommended.vertical_detect_n, c.current.vertical_detect_n, "N");
  row("vertical_release_n", c.recommended.vertical_release_n, c.current.vertical_release_n, "N");
  row("horizontal_detect_m", c.recommended.horizontal_detect_m, c.current.horizontal_detect_m, "m");
  row("horizontal_release_m", c.recommended.horizontal_release_m, c.current.horizontal_release_m, "m");
  for (const std::string& w : c.warnings) o << "  warning: " << w << "\n";
  return o.str();
}

std::string thresholds_yaml(const LogCalibration& c) {
  std::ostringstream o;
  char buf[256];
  o << "# Contact-detection thresholds recommended by `biped calib` from the free-swing force noise, and the mass\n"
       "# below the ankle sensors it fitted (sensor_foot_mass_kg: the two feet's mean, for the contact force estimate), of:\n";
  for (const std::string& p : c.log_paths) o << "#   " << p << "\n";
  std::snprintf(buf, sizeof buf, "# fitted foot mass: right %.4f kg, left %.4f kg (URDF %.4f kg); K_T %.0f N/m\n",
                c.feet[0].fit.mass_kg, c.feet[1].fit.mass_kg, c.feet[0].model_mass_kg, c.swing_stiffness_n_m);
  o << buf;
  o << "controller:\n  reactive:\n";
  std::snprintf(buf, sizeof buf,
                "    vertical_detect_n: %.6g\n    vertical_release_n: %.6g\n    horizontal_detect_m: %.6g\n"
                "    horizontal_release_m: %.6g\n    sensor_foot_mass_kg: %.6g\n",
                c.recommended.vertical_detect_n, c.recommended.vertical_release_n, c.recommended.horizontal_detect_m,
                c.recommended.horizontal_release_m, 0.5 * (c.feet[0].fit.mass_kg + c.feet[1].fit.mass_kg));
  o << buf;
  return o.str();
}

}  // namespace biped::calib
