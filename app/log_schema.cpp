#include "app/log_schema.h"

namespace biped::app {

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
recorder::MessageSpec truth_spec() {
  return make(Topics::kTruth, "biped/GroundTruth", field_specs(TruthRecord{}, visit_truth));
}
recorder::MessageSpec event_spec() {
  return make(Topics::kEvents, "biped/Event", field_specs(controller::Event{}, visit_event));
}

}  // namespace biped::app
