// Small synthetic walk logs for the plot tests: the real channel layouts (app/log_schema.h),
// known values, any channel left out on request.
#pragma once

#include <cmath>
#include <set>
#include <string>

#include "app/log_schema.h"
#include "app/scene_messages.h"
#include "plot/figure.h"
#include "recorder/mcap_writer.h"
#include "robot/robot_model.h"
#include "robot/urdf_loader.h"

namespace biped::plot::testing {

/// What the synthetic log contains.
struct SyntheticLog {
  std::set<std::string> omit;       ///< topics not written at all
  double duration_s = 4.0;          ///< ticks of 5 ms
  double cog_y_m = 0.2;             ///< every COG y series (ideal, reference, measured)
  double zmp_y_m = -0.2;            ///< every ZMP y series
  double force_n = 300.0;           ///< both ankle F_z
  bool reactive_params = false;     ///< add controller.reactive.* thresholds to the params
  bool urdf = true;                 ///< attach robot.urdf
  double speed_m_s = 0.1;           ///< forward motion of everything
  /// The layout before /tf: the link poses in /truth's field link_poses, no /tf or /tf_static.
  bool legacy_link_poses = false;
};

inline std::string hrp2_urdf_path() { return std::string(BIPED_SOURCE_DIR) + "/data/hrp2/hrp2.urdf"; }

/// Writes the log to `path`. Events: right lift-off at 1.0 s, right landing at 2.0 s, left
/// horizontal contact (x) at 2.5 s, left landing at 3.0 s.
inline void write_synthetic_log(const std::string& path, const SyntheticLog& o = {}) {
  const RobotModel model = load_urdf_file(hrp2_urdf_path());
  recorder::McapWriter w;
  w.open(path);
  // The legacy truth layout: today's fields, then every link's pose (x y z qw qx qy qz).
  std::vector<double> legacy_poses(7 * model.links.size(), 0.0);
  const auto visit_legacy_truth = [&legacy_poses](auto& x, auto&& v) {
    app::visit_truth_fields(x, v);
    v("link_poses", "m", legacy_poses);
  };
  recorder::MessageSpec truth = app::truth_spec();
  if (o.legacy_link_poses) truth.fields = app::field_specs(app::TruthRecord{}, visit_legacy_truth);
  const recorder::MessageSpec specs[4] = {app::sensors_spec(), app::telemetry_spec(), truth, app::event_spec()};
  std::uint16_t ch[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4; ++i)
    if (o.omit.count(specs[i].topic) == 0) ch[i] = w.add_channel(specs[i]);
  recorder::MessageBuilder bs(specs[0]), bt(specs[1]), btr(specs[2]), be(specs[3]);
  std::uint16_t ch_tf = 0;
  app::Ros1Buffer tf_bytes;
  const std::vector<bool> rigid(model.links.size(), false);
  w.add_metadata("scenario", {{"name", "synthetic"},
                              {"effective_yaml",
                               "name: synthetic\nduration_s: 4.0\nterrain:\n  tiles:\n    - center_xy_m: [0.25, -0.1]\n"
                               "      size_m: 0.2\n      corner_heights_m: [0.02, 0.02, 0.02, 0.02]\n"}});
  std::map<std::string, std::string> params{{"controller.com_height_m", "0.79"}};
  if (o.reactive_params) {
    params["controller.reactive.vertical_detect_n"] = "50.0";
    params["controller.reactive.horizontal_detect_m"] = "0.015";
  }
  w.add_metadata("params", params);
  if (o.urdf) {
    w.add_attachment("robot.urdf", "application/xml", std::vector<std::uint8_t>(model.urdf_xml.begin(), model.urdf_xml.end()), 0);
  }
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 0.62);
  const std::vector<Eigen::Isometry3d> poses0 = link_poses(model, X_WB, half_sitting_posture());
  if (!o.legacy_link_poses && o.omit.count(app::SceneTopics::kTf) == 0) {
    const std::uint16_t schema = w.add_schema(app::SceneTopics::kTfSchema, "ros1msg", app::tf_message_definition());
    ch_tf = w.add_channel(schema, app::SceneTopics::kTf, "ros1");
    const std::uint16_t ch_static = w.add_channel(schema, app::SceneTopics::kTfStatic, "ros1");
    app::encode_tf_static(model, poses0, rigid, 0, &tf_bytes);
    w.write(ch_static, 0, 0, tf_bytes.bytes());
  }
  const auto ticks = static_cast<std::uint64_t>(std::llround(o.duration_s / 0.005));
  for (std::uint64_t k = 0; k < ticks; ++k) {
    const std::uint64_t t_ns = k * 5000000ull;
    const double t = static_cast<double>(k) * 0.005;
    const double dx = o.speed_m_s * t;
    SensorFrame s;
    s.tick = k;
    s.time_s = t;
    s.ankle_ft[0].force_n = {1.0, 2.0, o.force_n};
    s.ankle_ft[1].force_n = {-1.0, -2.0, o.force_n};
    if (ch[0]) w.write(ch[0], t_ns, t_ns, app::encode(bs, s, app::visit_sensors));
    controller::Telemetry tel;
    tel.tick = k;
    tel.time_s = t;
    const bool ss_r = t >= 1.0 && t < 2.0, ss_l = t >= 2.2 && t < 3.2;
    tel.phase = ss_r || ss_l ? 2 : 1;
    tel.swing_foot = ss_r ? 0 : (ss_l ? 1 : -1);
    tel.ideal_cog_m = tel.ref_cog_m = {dx, o.cog_y_m};
    tel.measured_cog_m = {dx, o.cog_y_m, 0.79};
    tel.ideal_zmp_m = tel.ref_zmp_m = tel.measured_zmp_m = tel.desired_zmp_m = {dx, o.zmp_y_m};
    tel.measured_zmp_valid = 1;
    tel.support_min_m = {dx - 0.1, -0.3};
    tel.support_max_m = {dx + 0.1, 0.3};
    tel.foot_fz_n = {o.force_n, o.force_n};
    tel.sole_command_m = {dx, -0.1, 0.0, dx, 0.1, 0.0};
    if (ch[1]) w.write(ch[1], t_ns, t_ns, app::encode(bt, tel, app::visit_telemetry));
    app::TruthRecord tr;
    tr.tick = k;
    tr.time_s = t;
    tr.waist_position_m = {dx, 0.0, 0.62};
    tr.waist_orientation_wxyz = {1, 0, 0, 0};
    tr.com_m = {dx, o.cog_y_m, 0.79};
    tr.zmp_m = {dx, o.zmp_y_m};
    tr.right_sole_pose = {dx, -0.1, ss_r ? 0.03 : 0.0, 1, 0, 0, 0};
    tr.left_sole_pose = {dx, 0.1, ss_l ? 0.03 : 0.0, 1, 0, 0, 0};
    std::vector<Eigen::Isometry3d> poses = poses0;
    for (std::size_t l = 0; l < poses0.size(); ++l) {
      poses[l].translation().x() += dx;
      const Eigen::Quaterniond q(poses0[l].linear());
      const Eigen::Vector3d p = poses[l].translation();
      const double v[7] = {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
      for (int j = 0; j < 7; ++j) legacy_poses[7 * l + static_cast<std::size_t>(j)] = v[j];
    }
    if (ch[2]) {
      w.write(ch[2], t_ns, t_ns,
              o.legacy_link_poses ? app::encode(btr, tr, visit_legacy_truth) : app::encode(btr, tr, app::visit_truth));
    }
    if (ch_tf) {
      app::encode_tf(model, poses, rigid, t_ns, &tf_bytes);
      w.write(ch_tf, t_ns, t_ns, tf_bytes.bytes());
    }
    if (ch[3]) {
      auto event = [&](int foot, int kind, int axis) {
        controller::Event e;
        e.t_s = t;
        e.foot = foot;
        e.kind = kind;
        e.axis = axis;
        e.position_m = {dx, foot == 0 ? -0.1 : 0.1, 0.0};
        e.target_m = {dx + 0.05, foot == 0 ? -0.1 : 0.1, 0.0};
        w.write(ch[3], t_ns, t_ns, app::encode(be, e, app::visit_event));
      };
      if (k == 200) event(0, 0, -1);
      if (k == 400) event(0, 1, 2);
      if (k == 500) event(1, 2, 0);
      if (k == 600) event(1, 1, 2);
    }
  }
  w.close();
}

/// Pixels whose colour differs between two images of the same size.
inline std::size_t differing_pixels(const Image& a, const Image& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < a.rgb.size() && i + 2 < b.rgb.size(); i += 3) {
    n += a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2];
  }
  return n;
}

}  // namespace biped::plot::testing
