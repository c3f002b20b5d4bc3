#include "app/log_input.h"

#include "app/param_migrations.h"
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

int param_schema_version(const std::vector<recorder::MetadataRecord>& metadata, const std::string& path) {
  const recorder::MetadataRecord* r = find_metadata(metadata, MetadataNames::kParamSchema);
  if (r == nullptr) return 0;
  const auto it = r->values.find("version");
  const std::string text = it == r->values.end() ? "" : it->second;
  int v = -1;
  const bool digits = !text.empty() && text.size() < 9 && text.find_first_not_of("0123456789") == std::string::npos;
  if (digits) v = std::stoi(text);
  if (!digits) {
    throw InputError(path + ": metadata '" + std::string(MetadataNames::kParamSchema) + "' version = '" + text +
                     "': expected a non-negative integer (the parameter schema version)");
  }
  if (v > kParamSchemaVersion) {
    throw InputError(path + ": parameter schema version " + text + " is newer than this build's (" +
                     std::to_string(kParamSchemaVersion) +
                     "): this build does not know what the log's parameters mean; read it with a build of that version or later");
  }
  return v;
}

const std::string& log_scenario_yaml(const std::vector<recorder::MetadataRecord>& metadata, const std::string& path) {
  const recorder::MetadataRecord* md = find_metadata(metadata, MetadataNames::kScenario);
  if (md == nullptr || md->values.count("effective_yaml") == 0) {
    throw InputError(path + ": no '" + std::string(MetadataNames::kScenario) +
                     "' metadata record with 'effective_yaml': the walk plan cannot be rebuilt from this log");
  }
  return md->values.at("effective_yaml");
}

LogParams read_log_params(const std::vector<recorder::MetadataRecord>& metadata, const std::string& path) {
  const recorder::MetadataRecord* md = find_metadata(metadata, MetadataNames::kParams);
  if (md == nullptr || md->values.empty()) {
    throw InputError(path + ": no '" + std::string(MetadataNames::kParams) + "' metadata record: the parameters are unknown");
  }
  LogParams out;
  out.schema_version = param_schema_version(metadata, path);
  std::vector<ParamEntry> entries;
  for (const auto& [k, v] : md->values) entries.push_back({k, v, path + " (params metadata)"});
  out.params = from_entries(entries);
  out.notes = migrate_params(out.params, out.schema_version, path);
  out.migrated = out.schema_version < kParamSchemaVersion;
  return out;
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

std::vector<std::string> missing_for_replay(recorder::McapReader& reader) {
  std::vector<std::string> missing;
  try {
    const std::vector<recorder::MetadataRecord> md = reader.metadata();
    const recorder::MetadataRecord* p = find_metadata(md, MetadataNames::kParams);
    if (p == nullptr || p->values.empty()) missing.push_back(std::string("metadata '") + MetadataNames::kParams + "'");
    const recorder::MetadataRecord* s = find_metadata(md, MetadataNames::kScenario);
    if (s == nullptr || s->values.count("effective_yaml") == 0) {
      missing.push_back(std::string("metadata '") + MetadataNames::kScenario + "' with 'effective_yaml'");
    }
  } catch (const InputError& e) {
    missing.push_back(std::string("readable metadata (") + e.what() + ")");
  }
  try {
    bool urdf = false;
    for (const recorder::AttachmentRecord& a : reader.attachments()) urdf = urdf || a.name == MetadataNames::kUrdfAttachment;
    if (!urdf) missing.push_back(std::string("attachment '") + MetadataNames::kUrdfAttachment + "'");
  } catch (const InputError& e) {
    missing.push_back(std::string("readable attachments (") + e.what() + ")");
  }
  for (const char* topic : {Topics::kSensors, Topics::kCommand, Topics::kController}) {
    const recorder::ChannelInfo* c = reader.find_channel(topic);
    if (c == nullptr) {
      missing.push_back(std::string("channel ") + topic);
      continue;
    }
    const auto& counts = reader.statistics().channel_message_counts;
    const auto it = counts.find(c->id);
    if (it == counts.end() || it->second == 0) missing.push_back(std::string("messages on ") + topic);
  }
  return missing;
}

}  // namespace biped::app
