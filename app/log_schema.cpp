#include "app/log_schema.h"

namespace biped::app {

TruthRecord make_truth_record(const sim::GroundTruth& t) {
  TruthRecord r;
  make_truth_record(t, &r);
  return r;
}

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
    for (int i = 0; i < t.contact_count[static_cast<std::size_t>(f)] && i < sim::kMaxTruthContacts; ++i) {
      const Eigen::Vector3d& p = t.contact_points_m[static_cast<std::size_t>(f)][static_cast<std::size_t>(i)];
      pts[static_cast<std::size_t>(3 * i)] = p.x();
      pts[static_cast<std::size_t>(3 * i + 1)] = p.y();
      pts[static_cast<std::size_t>(3 * i + 2)] = p.z();
    }
  }
  r.zmp_m = {t.zmp_m.x(), t.zmp_m.y()};
  pose(r.right_sole_pose.data(), t.X_W_sole[0]);
  pose(r.left_sole_pose.data(), t.X_W_sole[1]);
  r.link_poses.resize(7 * t.link_poses.size());
  for (std::size_t i = 0; i < t.link_poses.size(); ++i) pose(&r.link_poses[7 * i], t.link_poses[i]);
}

namespace {
recorder::MessageSpec make(const char* topic, const char* schema, std::vector<recorder::FieldSpec> fields) {
  recorder::MessageSpec s;
  s.topic = topic;
  s.schema_name = schema;
  s.fields = std::move(fields);
  return s;
}
}  // namespace

recorder::MessageSpec sensors_spec() {
  return make(Topics::kSensors, "biped/SensorFrame", field_specs(SensorFrame{}, visit_sensors));
}
recorder::MessageSpec command_spec() {
  return make(Topics::kCommand, "biped/JointCommand", field_specs(JointCommand{}, visit_command));
}
recorder::MessageSpec telemetry_spec() {
  return make(Topics::kController, "biped/ControllerTelemetry", field_specs(controller::Telemetry{}, visit_telemetry));
}
recorder::MessageSpec truth_spec(std::size_t link_count) {
  TruthRecord r;
  r.link_poses.assign(7 * link_count, 0.0);
  return make(Topics::kTruth, "biped/GroundTruth", field_specs(r, visit_truth));
}
recorder::MessageSpec event_spec() {
  return make(Topics::kEvents, "biped/Event", field_specs(controller::Event{}, visit_event));
}

}  // namespace biped::app
