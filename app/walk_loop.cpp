#include "app/walk_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/log_schema.h"
#include "app/param_migrations.h"
#include "app/params.h"
#include "app/scene_messages.h"
#include "controller/kinematics.h"
#include "controller/support_polygon.h"
#include "controller/walking_controller.h"
#include "recorder/mcap_writer.h"
#include "sim/simulation.h"

#ifndef BIPED_VERSION
#define BIPED_VERSION "0.0.0"
#endif
#ifndef BIPED_GIT_REV
#define BIPED_GIT_REV "unknown"
#endif

namespace biped::app {
namespace {

static_assert(kTruthRecordContacts == sim::kMaxTruthContacts, "the truth record holds every contact point");

/// The ground truth flattened for logging into `out`.
void make_truth_record(const sim::GroundTruth& t, TruthRecord* out) {
  TruthRecord& r = *out;
  r.tick = t.tick;
  r.time_s = t.time_s;
  auto put3 = [](std::array<double, 3>& a, const Eigen::Vector3d& v) { a = {v.x(), v.y(), v.z()}; };
  auto pose = [](double* out, const Eigen::Isometry3d& X) {
    const Eigen::Quaterniond q(X.linear());
    out[0] = X.translation().x();
    out[1] = X.translation().y();
    out[2] = X.translation().z();
    out[3] = q.w();
    out[4] = q.x();
    out[5] = q.y();
    out[6] = q.z();
  };
  put3(r.waist_position_m, t.X_W_waist.translation());
  const Eigen::Quaterniond qw(t.X_W_waist.linear());
  r.waist_orientation_wxyz = {qw.w(), qw.x(), qw.y(), qw.z()};
  put3(r.waist_velocity_m_s, t.waist_velocity_m_s);
  put3(r.waist_angular_velocity_rad_s, t.waist_angular_velocity_rad_s);
  put3(r.com_m, t.com_m);
  put3(r.com_velocity_m_s, t.com_velocity_m_s);
  put3(r.right_contact_force_n, t.contact_force_n[0]);
  put3(r.left_contact_force_n, t.contact_force_n[1]);
  put3(r.right_contact_torque_origin_nm, t.contact_torque_origin_nm[0]);
  put3(r.left_contact_torque_origin_nm, t.contact_torque_origin_nm[1]);
  r.contact_count = {static_cast<double>(t.contact_count[0]), static_cast<double>(t.contact_count[1])};
  r.right_contact_points_m.fill(0.0);  // slots past the contact count stay zero, as in a fresh record
  r.left_contact_points_m.fill(0.0);
  for (int f = 0; f < 2; ++f) {
    auto& pts = f == 0 ? r.right_contact_points_m : r.left_contact_points_m;
    for (int i = 0; i < t.contact_count[static_cast<std::size_t>(f)] && i < kTruthRecordContacts; ++i) {
      const Eigen::Vector3d& p = t.contact_points_m[static_cast<std::size_t>(f)][static_cast<std::size_t>(i)];
      pts[static_cast<std::size_t>(3 * i)] = p.x();
      pts[static_cast<std::size_t>(3 * i + 1)] = p.y();
      pts[static_cast<std::size_t>(3 * i + 2)] = p.z();
    }
  }
  r.zmp_m = {t.zmp_m.x(), t.zmp_m.y()};
  pose(r.right_sole_pose.data(), t.X_W_sole[0]);
  pose(r.left_sole_pose.data(), t.X_W_sole[1]);
}


// Ticks on either side of a phase change that the ZMP-in-polygon check leaves out.
constexpr std::uint64_t kTransitionTicks = 10;

struct PendingZmp {
  std::uint64_t tick = 0;
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();       // from the ankle sensors
  Eigen::Vector2d true_zmp = Eigen::Vector2d::Zero();  // from the simulator's contact forces (NaN: none)
  std::array<Eigen::Vector2d, controller::kTelemetryPolygonVertices> poly;
  int count = 0;
};

// Distance of p outside a convex counter-clockwise polygon (0 inside).
double polygon_outside(const std::array<Eigen::Vector2d, controller::kTelemetryPolygonVertices>& v, int n,
                       const Eigen::Vector2d& p) {
  bool inside = true;
  double best = 1e9;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d a = v[static_cast<std::size_t>(i)], b = v[static_cast<std::size_t>((i + 1) % n)];
    const Eigen::Vector2d ab = b - a;
    if (ab.x() * (p - a).y() - ab.y() * (p - a).x() < -1e-12) inside = false;
    const double t = std::clamp((p - a).dot(ab) / std::max(1e-12, ab.squaredNorm()), 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).norm());
  }
  return inside ? 0.0 : best;
}

// What the robot stands on at the first large tilt: per sole the simulator's contact points,
// the area of their hull in the ground plane, and the sole's roll and pitch.
WalkSummary::LargeTilt large_tilt(const sim::GroundTruth& t, double tilt_deg, const controller::Telemetry& tm) {
  WalkSummary::LargeTilt lt;
  lt.t_s = t.time_s;
  lt.tilt_deg = tilt_deg;
  lt.phase = tm.phase;
  lt.swing_foot = tm.swing_foot;
  const Eigen::Vector2d waist = controller::roll_pitch_of(t.X_W_waist.linear()) * (180.0 / M_PI);
  lt.waist_roll_deg = waist.x();
  lt.waist_pitch_deg = waist.y();
  for (int f = 0; f < 2; ++f) {
    const std::size_t fi = static_cast<std::size_t>(f);
    const int n = std::min(t.contact_count[fi], static_cast<int>(controller::ConvexPolygon::kMaxVertices));
    std::array<Eigen::Vector2d, controller::ConvexPolygon::kMaxVertices> pts;
    for (int i = 0; i < n; ++i) pts[static_cast<std::size_t>(i)] = t.contact_points_m[fi][static_cast<std::size_t>(i)].head<2>();
    const double area_m2 = controller::ConvexPolygon::hull(pts.data(), static_cast<std::size_t>(n)).area_m2();
    const Eigen::Vector2d rp = controller::roll_pitch_of(t.X_W_sole[fi].linear()) * (180.0 / M_PI);
    lt.contact_points[fi] = t.contact_count[fi];
    lt.contact_area_cm2[fi] = area_m2 * 1e4;
    lt.sole_roll_deg[fi] = rp.x();
    lt.sole_pitch_deg[fi] = rp.y();
  }
  return lt;
}

std::uint64_t fnv(std::uint64_t h, const void* p, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(p);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= b[i];
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

const char* phase_name(int phase, int swing) {
  if (phase == static_cast<int>(controller::WalkPhase::kSingleSupport)) {
    return swing == kRight ? "single support (right swings)" : "single support (left swings)";
  }
  return phase == static_cast<int>(controller::WalkPhase::kDoubleSupport) ? "double support" : "standing";
}

std::string hash_hex(std::uint64_t hash) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

std::string build_id() { return std::string(BIPED_VERSION) + "+" + BIPED_GIT_REV + " " + __DATE__ " " __TIME__; }

WalkSummary run_walk(const Scenario& scenario, const ParamSet& params, const RobotModel& model,
                     const WalkOptions& options) {
  const sim::SimParams sim_params = bind_sim_params(params);
  const controller::ControllerParams ctrl_params = bind_controller_params(params);
  const controller::WalkPlanParams plan = walk_plan(scenario);
  check_all_used(params);
  if (options.truth_period_ticks < 1 || options.truth_period_ticks > 200) {
    throw InputError("WalkOptions.truth_period_ticks = " + std::to_string(options.truth_period_ticks) +
                     " (allowed [1, 200])");
  }
  sim::Simulation sim(model, sim_setup(scenario, sim_params));
  controller::WalkingController ctrl(model, ctrl_params, plan);

  // Recorder.
  std::unique_ptr<recorder::McapWriter> log;
  std::unique_ptr<recorder::MessageBuilder> b_sensors, b_command, b_tel, b_truth, b_event;
  std::uint16_t ch_sensors = 0, ch_command = 0, ch_tel = 0, ch_truth = 0, ch_event = 0;
  TruthRecord truth_record;
  // The 3D scene (Foxglove / RViz): /tf with /truth, the fixed transforms once on /tf_static,
  // the markers at their own rates, the URDF once.
  std::uint16_t ch_tf = 0, ch_tf_static = 0, ch_scene = 0, ch_scene_footprints = 0, ch_scene_static = 0;
  std::unique_ptr<SceneRecorder> scene;
  Ros1Buffer scene_buffer;
  std::vector<bool> rigid_to_parent(model.links.size(), false);
  for (std::size_t l = 0; l < model.links.size(); ++l) rigid_to_parent[l] = sim.link_rigid_to_parent(l);
  const auto truth_period = static_cast<std::uint64_t>(options.truth_period_ticks);
  if (!options.log_path.empty()) {
    recorder::McapWriterOptions wo;
    wo.profile = "";
    wo.library = std::string("biped ") + BIPED_VERSION;
    // zstd's fast mode -3: the flat walk's log 247.5 kB per simulated s against 233.6 at level 1,
    // for 0.4 ms less CPU per simulated second (bench_log_size); with the tree stepper that is
    // 1.5 % of the walk's time.
    wo.zstd_level = -3;
    log = std::make_unique<recorder::McapWriter>(wo);
    log->open(options.log_path);
    const recorder::MessageSpec specs[] = {sensors_spec(), command_spec(), telemetry_spec(),
                                           truth_spec(), event_spec()};
    ch_sensors = log->add_channel(specs[0]);
    ch_command = log->add_channel(specs[1]);
    ch_tel = log->add_channel(specs[2]);
    ch_truth = log->add_channel(specs[3]);
    ch_event = log->add_channel(specs[4]);
    b_sensors = std::make_unique<recorder::MessageBuilder>(specs[0]);
    b_command = std::make_unique<recorder::MessageBuilder>(specs[1]);
    b_tel = std::make_unique<recorder::MessageBuilder>(specs[2]);
    b_truth = std::make_unique<recorder::MessageBuilder>(specs[3]);
    b_event = std::make_unique<recorder::MessageBuilder>(specs[4]);
    log->add_metadata(MetadataNames::kScenario, {{"name", scenario.name},
                                                 {"source_path", scenario.source_path},
                                                 {"effective_yaml", scenario.effective_yaml}});
    std::map<std::string, std::string> pm;
    for (const ParamEntry& e : params.entries()) pm[e.key] = e.value_text;
    log->add_metadata(MetadataNames::kParams, pm);
    log->add_metadata(MetadataNames::kParamSchema, {{"version", std::to_string(kParamSchemaVersion)}});
    log->add_metadata(MetadataNames::kBuild, {{"version", BIPED_VERSION},
                                              {"git_revision", BIPED_GIT_REV},
                                              {"compiler", __VERSION__},
                                              {"build_id", build_id()}});
    log->add_metadata(MetadataNames::kRun, {{"seed", std::to_string(scenario.seed)},
                                            {"duration_s", format_double(scenario.duration_s)},
                                            {"upper_body", upper_body_name(scenario.robot.upper_body)},
                                            {"control_period_ns", std::to_string(kControlPeriod_ns)}});
    log->add_attachment(MetadataNames::kUrdfAttachment, "application/xml",
                        std::vector<std::uint8_t>(model.urdf_xml.begin(), model.urdf_xml.end()), 0);
    const std::uint16_t tf_schema = log->add_schema(SceneTopics::kTfSchema, "ros1msg", tf_message_definition());
    ch_tf = log->add_channel(tf_schema, SceneTopics::kTf, "ros1");
    ch_tf_static = log->add_channel(tf_schema, SceneTopics::kTfStatic, "ros1");
    const std::uint16_t ch_description = log->add_channel(
        log->add_schema(SceneTopics::kStringSchema, "ros1msg", string_definition()), SceneTopics::kRobotDescription, "ros1");
    const std::uint16_t marker_schema =
        log->add_schema(SceneTopics::kMarkerArraySchema, "ros1msg", marker_array_definition());
    ch_scene_static = log->add_channel(marker_schema, SceneTopics::kSceneStatic, "ros1");
    ch_scene_footprints = log->add_channel(marker_schema, SceneTopics::kSceneFootprints, "ros1");
    ch_scene = log->add_channel(marker_schema, SceneTopics::kScene, "ros1");
    encode_string(model.urdf_xml, &scene_buffer);
    log->write(ch_description, 0, 0, scene_buffer.bytes());
    encode_tf_static(model, sim.truth().link_poses, rigid_to_parent, 0, &scene_buffer);
    log->write(ch_tf_static, 0, 0, scene_buffer.bytes());
    scene = std::make_unique<SceneRecorder>(model, scenario.terrain.tiles, SceneParams{});
  }

  WalkSummary s;
  s.scenario = scenario.name;
  const Eigen::Vector3d waist0 = sim.truth().X_W_waist.translation();
  s.min_waist_height_m = waist0.z();
  const std::uint64_t ticks = static_cast<std::uint64_t>(std::llround(scenario.duration_s / kControlPeriod_s));
  const auto wall0 = std::chrono::steady_clock::now();
  std::uint64_t hash = 1469598103934665603ull;
  double next_progress = 0.0;
  std::uint64_t k = 0;
  int last_phase = -1;
  std::uint64_t last_change = 0;
  std::deque<PendingZmp> pending_zmp;
  std::array<double, 2> touch_s = {-1.0, -1.0};  // first touch of each foot's current swing (truth)
  std::array<bool, 2> descending = {false, false};
  // Sole pitch (truth, deg, + = toe down) when the foot left the ground and when it touched.
  std::array<double, 2> leave_pitch = {0.0, 0.0}, touch_pitch = {0.0, 0.0};
  bool tilt_rearmed = true;
  auto sole_pitch_deg = [](const Eigen::Isometry3d& X) { return controller::roll_pitch_of(X.linear()).y() * 180.0 / M_PI; };
  for (; k < ticks; ++k) {
    const SensorFrame frame = sim.sensors();
    const controller::ControllerOutput& out = ctrl.step(frame);
    const std::uint64_t t_ns = k * kControlPeriod_ns;
    hash = fnv(hash, out.command.q_des_rad.data(), sizeof(double) * kNumJoints);
    if (log) {
      log->write(ch_sensors, t_ns, t_ns, encode(*b_sensors, frame, visit_sensors));
      log->write(ch_command, t_ns, t_ns, encode(*b_command, out.command, visit_command));
      log->write(ch_tel, t_ns, t_ns, encode(*b_tel, out.telemetry, visit_telemetry));
      if (k % truth_period == 0) {
        make_truth_record(sim.truth(), &truth_record);
        log->write(ch_truth, t_ns, t_ns, encode(*b_truth, truth_record, visit_truth));
      }
      for (int e = 0; e < out.event_count; ++e) {
        log->write(ch_event, t_ns, t_ns, encode(*b_event, out.events[static_cast<std::size_t>(e)], visit_event));
      }
      if (k % truth_period == 0) {
        encode_tf(model, sim.truth().link_poses, rigid_to_parent, t_ns, &scene_buffer);
        log->write(ch_tf, t_ns, t_ns, scene_buffer.bytes());
      }
      const SceneRecorder::Due due = scene->step(t_ns, out.telemetry, out.events.data(), out.event_count,
                                                 ctrl.footprints(), sim.truth().X_W_sole);
      if (due.static_markers) log->write(ch_scene_static, t_ns, t_ns, scene->static_message());
      if (due.footprints) log->write(ch_scene_footprints, t_ns, t_ns, scene->footprints_message());
      if (due.scene) log->write(ch_scene, t_ns, t_ns, scene->scene_message());
    }
    for (int e = 0; e < out.event_count; ++e) {
      const controller::Event& ev = out.events[static_cast<std::size_t>(e)];
      s.events.push_back(ev);
      if (ev.kind == static_cast<int>(controller::EventKind::kLiftOff)) touch_s[static_cast<std::size_t>(ev.foot)] = -1.0;
      if (ev.kind == static_cast<int>(controller::EventKind::kLanding)) {
        const std::size_t fi = static_cast<std::size_t>(ev.foot);
        s.landings.push_back({ev.foot, touch_s[fi], ev.t_s, leave_pitch[fi], touch_s[fi] >= 0.0 ? touch_pitch[fi] : 0.0});
      }
    }
    // The measured ZMP (ankle sensors) against the controller's support polygon, away from phase
    // transitions (within kTransitionTicks of a phase change the load is still moving across).
    {
      const controller::Telemetry& tm = out.telemetry;
      if (tm.phase != last_phase) {
        last_phase = tm.phase;
        last_change = k;
      }
      if (tm.measured_zmp_valid && k >= last_change + kTransitionTicks && tm.support_vertex_count >= 3) {
        std::array<Eigen::Vector2d, controller::kTelemetryPolygonVertices> poly;
        for (int i = 0; i < tm.support_vertex_count; ++i) poly[static_cast<std::size_t>(i)] = {tm.support_polygon_m[2 * i], tm.support_polygon_m[2 * i + 1]};
        // The true ZMP only while no foot the controller counts as swinging touches anything (a
        // swing foot against an obstacle carries load outside the stance polygon).
        const sim::GroundTruth& truth = sim.truth();
        const bool swing_free = tm.swing_foot < 0 || truth.contact_count[static_cast<std::size_t>(tm.swing_foot)] == 0;
        const Eigen::Vector2d nan(std::nan(""), std::nan(""));
        pending_zmp.push_back({k, Eigen::Vector2d(tm.measured_zmp_m[0], tm.measured_zmp_m[1]), swing_free ? truth.zmp_m : nan,
                               poly, tm.support_vertex_count});
      }
      // A sample counts once the next kTransitionTicks are known to hold no phase change either.
      while (!pending_zmp.empty() && pending_zmp.front().tick + kTransitionTicks <= k) {
        const PendingZmp& z = pending_zmp.front();
        if (z.tick + kTransitionTicks <= last_change || last_change <= z.tick) {
          if (last_change <= z.tick || z.tick + kTransitionTicks < last_change) {
            // The logged polygon is the soles shrunk by the support margin: measure against the soles.
            s.max_zmp_outside_m = std::max(s.max_zmp_outside_m,
                                           std::max(0.0, polygon_outside(z.poly, z.count, z.zmp) - ctrl_params.support_margin_m));
            if (z.true_zmp.allFinite()) {
              s.max_true_zmp_outside_m = std::max(
                  s.max_true_zmp_outside_m, std::max(0.0, polygon_outside(z.poly, z.count, z.true_zmp) - ctrl_params.support_margin_m));
            }
          }
        }
        pending_zmp.pop_front();
      }
    }
    {
      // The controller's waist roll and pitch against the simulator's, at the frame's time.
      const Eigen::Vector2d rp = controller::roll_pitch_of(sim.truth().X_W_waist.linear());
      const double err = std::max(std::abs(out.telemetry.imu_roll_pitch_rad[0] - rp.x()),
                                  std::abs(out.telemetry.imu_roll_pitch_rad[1] - rp.y()));
      s.max_attitude_error_deg = std::max(s.max_attitude_error_deg, err * 180.0 / M_PI);
    }
    sim.step(out.command);
    const sim::GroundTruth& t = sim.truth();
    const double tilt = std::acos(std::clamp(t.X_W_waist.linear()(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
    s.max_tilt_deg = std::max(s.max_tilt_deg, tilt);
    // A tilt past kLargeTilt_deg starts a new excursion only after the waist has come back
    // below half of it (an oscillation about the threshold is one excursion).
    if (tilt < 0.5 * kLargeTilt_deg) tilt_rearmed = true;
    if (tilt > kLargeTilt_deg && tilt_rearmed) {
      tilt_rearmed = false;
      s.fall.start = large_tilt(t, tilt, out.telemetry);
      if (s.first_large_tilt.t_s < 0.0) s.first_large_tilt = s.fall.start;
    }
    // The swing's touch-down, seen by the simulator: the first tick after the foot has risen
    // (its contact force gone) at which it carries kTouchForce_n again.
    for (int f = 0; f < 2; ++f) {
      const std::size_t fi = static_cast<std::size_t>(f);
      if (touch_s[fi] >= 0.0 && t.time_s <= touch_s[fi] + kImpactWindow_s + 1e-9) {
        s.max_landing_impact_n = std::max(s.max_landing_impact_n, t.contact_force_n[fi].z());
      }
      const bool swinging = out.telemetry.swing_foot == f;
      if (!swinging) {
        descending[fi] = false;
        continue;
      }
      if (t.contact_force_n[fi].z() < 1.0 && !descending[fi]) {
        descending[fi] = true;
        leave_pitch[fi] = sole_pitch_deg(t.X_W_sole[fi]);
      }
      if (descending[fi] && touch_s[fi] < 0.0 && t.contact_force_n[fi].z() > kTouchForce_n) {
        touch_s[fi] = t.time_s;
        touch_pitch[fi] = sole_pitch_deg(t.X_W_sole[fi]);
      }
    }
    if (out.telemetry.swing_foot >= 0 && out.telemetry.contact_state[3 * out.telemetry.swing_foot + 2] == 0.0) {
      // A collision of the swinging foot (it pushes more sideways than down), not its landing.
      const Eigen::Vector3d& f = t.contact_force_n[static_cast<std::size_t>(out.telemetry.swing_foot)];
      const double fh = std::hypot(f.x(), f.y());
      if (fh > std::abs(f.z())) {
        s.max_swing_horizontal_force_n = std::max(s.max_swing_horizontal_force_n, fh);
        s.swing_horizontal_impulse_ns += fh * kControlPeriod_s;
      }
    }
    s.min_waist_height_m = std::min(s.min_waist_height_m, t.X_W_waist.translation().z());
    s.ik_failures = out.telemetry.ik_failures;
    s.solver_messages = sim.solver_messages();
    if (options.progress && t.time_s >= next_progress) {
      std::fprintf(stderr, "\r  t = %6.2f / %.2f s  %-30s steps %d/%d ", t.time_s, scenario.duration_s,
                   phase_name(out.telemetry.phase, out.telemetry.swing_foot), ctrl.steps_completed(),
                   static_cast<int>(ctrl.footprints().size()) - 2);
      next_progress += 0.1;
    }
    if (!s.fell && (tilt > kFallTilt_deg || t.X_W_waist.translation().z() < kFallWaistHeight_m)) {
      // The first tick that meets a fall criterion is the fall (a run that goes on after it,
      // stop_on_fall false, keeps this record).
      s.fell = true;
      s.fall_time_s = t.time_s;
      const Eigen::Vector2d rp = controller::roll_pitch_of(t.X_W_waist.linear());
      s.fall.direction = fall_direction(rp.x(), rp.y());
      s.fall.waist_roll_deg = rp.x() * 180.0 / M_PI;
      s.fall.waist_pitch_deg = rp.y() * 180.0 / M_PI;
      s.fall.steps_completed = ctrl.steps_completed();
      s.fall.after_last_step = ctrl.steps_completed() >= static_cast<int>(ctrl.footprints().size()) - 2;
      for (auto e = s.events.rbegin(); e != s.events.rend(); ++e) {
        if (e->kind != static_cast<int>(controller::EventKind::kLanding)) continue;
        s.fall.last_landing_foot = e->foot;
        s.fall.since_last_landing_s = t.time_s - e->t_s;
        break;
      }
      if (options.stop_on_fall) {
        ++k;
        break;
      }
    }
  }
  if (options.progress) std::fprintf(stderr, "\n");
  if (log) log->close();
  s.ticks = k;
  s.sim_time_s = sim.time_s();
  s.distance_m = sim.truth().X_W_waist.translation().x() - waist0.x();
  s.planned_distance_m = ctrl.planned_distance_m();
  s.steps_completed = ctrl.steps_completed();
  s.steps_planned = static_cast<int>(ctrl.footprints().size()) - 2;
  s.walk_completed = !s.fell && (plan.enabled ? ctrl.walk_finished() : true);
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  s.realtime_factor = s.wall_time_s > 0 ? s.sim_time_s / s.wall_time_s : 0.0;
  s.command_hash = hash;
  return s;
}

const char* fall_direction(double roll_rad, double pitch_rad) {
  if (std::abs(pitch_rad) >= std::abs(roll_rad)) return pitch_rad >= 0.0 ? "forward" : "backward";
  return roll_rad >= 0.0 ? "right" : "left";
}

std::string summary_json(const WalkSummary& s) {
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["fell"] = s.fell;
  if (s.fell) j["fall_time_s"] = s.fall_time_s;
  j["walk_completed"] = s.walk_completed;
  j["sim_time_s"] = s.sim_time_s;
  j["distance_m"] = s.distance_m;
  j["planned_distance_m"] = s.planned_distance_m;
  j["steps_completed"] = s.steps_completed;
  j["steps_planned"] = s.steps_planned;
  j["max_tilt_deg"] = s.max_tilt_deg;
  auto tilt_json = [](const WalkSummary::LargeTilt& lt) {
    nlohmann::ordered_json o;
    o["t_s"] = lt.t_s;
    o["tilt_deg"] = lt.tilt_deg;
    o["direction"] = fall_direction(lt.waist_roll_deg * M_PI / 180.0, lt.waist_pitch_deg * M_PI / 180.0);
    o["waist_roll_deg"] = lt.waist_roll_deg;
    o["waist_pitch_deg"] = lt.waist_pitch_deg;
    o["phase"] = phase_name(lt.phase, lt.swing_foot);
    nlohmann::ordered_json feet = nlohmann::ordered_json::array();
    for (int f = 0; f < 2; ++f) {
      const std::size_t fi = static_cast<std::size_t>(f);
      nlohmann::ordered_json ft;
      ft["foot"] = f == kRight ? "right" : "left";
      ft["contact_points"] = lt.contact_points[fi];
      ft["contact_area_cm2"] = lt.contact_area_cm2[fi];
      ft["sole_roll_deg"] = lt.sole_roll_deg[fi];
      ft["sole_pitch_deg"] = lt.sole_pitch_deg[fi];
      feet.push_back(ft);
    }
    o["soles"] = feet;
    return o;
  };
  if (s.first_large_tilt.t_s >= 0.0) {
    j["first_large_tilt"] = tilt_json(s.first_large_tilt);
  } else {
    j["first_large_tilt"] = nullptr;
  }
  if (s.fell) {
    nlohmann::ordered_json o;
    if (s.fall.start.t_s >= 0.0) {
      o["start"] = tilt_json(s.fall.start);
    } else {
      o["start"] = nullptr;  // fell without tilting (the waist too low)
    }
    o["direction"] = s.fall.direction;
    o["waist_roll_deg"] = s.fall.waist_roll_deg;
    o["waist_pitch_deg"] = s.fall.waist_pitch_deg;
    o["steps_completed"] = s.fall.steps_completed;
    o["after_last_step"] = s.fall.after_last_step;
    if (s.fall.last_landing_foot >= 0) {
      o["last_landing_foot"] = foot_name(s.fall.last_landing_foot);
    } else {
      o["last_landing_foot"] = nullptr;
    }
    o["since_last_landing_s"] = s.fall.since_last_landing_s;
    j["fall"] = o;
  } else {
    j["fall"] = nullptr;
  }
  j["max_attitude_error_deg"] = s.max_attitude_error_deg;
  j["max_swing_horizontal_force_n"] = s.max_swing_horizontal_force_n;
  j["swing_horizontal_impulse_ns"] = s.swing_horizontal_impulse_ns;
  j["min_waist_height_m"] = s.min_waist_height_m;
  j["max_zmp_outside_support_m"] = s.max_zmp_outside_m;
  j["max_true_zmp_outside_support_m"] = s.max_true_zmp_outside_m;
  j["max_landing_impact_n"] = s.max_landing_impact_n;
  j["ik_failures"] = s.ik_failures;
  j["solver_messages"] = s.solver_messages;
  nlohmann::ordered_json ev = nlohmann::ordered_json::array();
  for (const controller::Event& e : s.events) {
    nlohmann::ordered_json o;
    o["t_s"] = e.t_s;
    o["foot"] = foot_name(e.foot);
    o["kind"] = controller::event_kind_name(static_cast<controller::EventKind>(e.kind));
    if (e.axis >= 0) o["axis"] = std::string(1, "xyz"[e.axis]);
    o["value"] = e.value;
    o["position_m"] = e.position_m;
    o["target_m"] = e.target_m;
    ev.push_back(o);
  }
  j["events"] = ev;
  nlohmann::ordered_json la = nlohmann::ordered_json::array();
  for (const WalkSummary::Landing& l : s.landings) {
    nlohmann::ordered_json o;
    o["foot"] = foot_name(l.foot);
    o["touch_t_s"] = l.touch_t_s;
    o["detected_t_s"] = l.detected_t_s;
    o["leave_sole_pitch_deg"] = l.leave_sole_pitch_deg;
    o["touch_sole_pitch_deg"] = l.touch_sole_pitch_deg;
    // In control ticks: 0 = detected at the first tick whose sensor frame could show the touch.
    o["detection_delay_ticks"] =
        l.touch_t_s >= 0.0 ? static_cast<int>(std::lround((l.detected_t_s - l.touch_t_s) / kControlPeriod_s)) : -1;
    la.push_back(o);
  }
  j["landings"] = la;
  j["ticks"] = s.ticks;
  j["command_hash"] = hash_hex(s.command_hash);
  j["wall_time_s"] = s.wall_time_s;
  j["realtime_factor"] = s.realtime_factor;
  return j.dump(2) + "\n";
}

}  // namespace biped::app
