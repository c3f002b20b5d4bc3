#include "app/log_input.h"

#include "robot/urdf_loader.h"

namespace biped::app {

InChannel open_channel(const recorder::McapReader& reader, const std::string& path, const std::string& topic,
                       const recorder::MessageSpec* spec, bool required) {
  InChannel c;
  c.info = reader.find_channel(topic);
  if (c.info == nullptr) {
    if (required) throw InputError(path + ": no " + topic + " channel: not a biped walk log");
    return c;
  }
  c.id = c.info->id;
  c.schema = reader.schema_of(c.id);
  if (c.schema == nullptr || c.schema->encoding != "ros1msg" || c.info->message_encoding != "ros1") {
    throw InputError(path + ": channel " + topic + " is not ros1 with a ros1msg schema");
  }
  try {
    c.decoder = std::make_unique<recorder::MessageDecoder>(c.schema->data);
  } catch (const InputError& e) {
    throw InputError(path + ": channel " + topic + ": " + e.what());
  }
  c.same_schema = spec != nullptr && spec->schema_text() == c.schema->data;
  return c;
}

const recorder::MetadataRecord* find_metadata(const std::vector<recorder::MetadataRecord>& metadata,
                                              const std::string& name) {
  for (const recorder::MetadataRecord& r : metadata) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

RobotModel robot_model_from_log(recorder::McapReader& reader, const std::string& path) {
  for (const recorder::AttachmentRecord& a : reader.attachments()) {
    if (a.name == MetadataNames::kUrdfAttachment) {
      return parse_urdf(std::string(a.data.begin(), a.data.end()),
                        path + " (attachment " + MetadataNames::kUrdfAttachment + ")");
    }
  }
  throw InputError(path + ": no '" + std::string(MetadataNames::kUrdfAttachment) +
                   "' attachment: the robot model cannot be rebuilt from this log");
}

}  // namespace biped::app
