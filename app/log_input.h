// Reading a walk log back: the channels with their decoders, the metadata records and the robot
// model stored in the log. Shared by everything that rebuilds something from a log alone
// (replay, calib), so that every reader accepts and rejects the same logs with the same words.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/config.h"
#include "app/log_schema.h"
#include "recorder/mcap_reader.h"
#include "recorder/message.h"
#include "base/input_error.h"
#include "robot/robot_model.h"

namespace biped::app {

/// One channel of a log with its schema decoder.
struct InChannel {
  std::uint16_t id = 0;
  const recorder::ChannelInfo* info = nullptr;  ///< nullptr: the channel is absent (not required)
  const recorder::SchemaInfo* schema = nullptr;
  std::unique_ptr<recorder::MessageDecoder> decoder;
  bool same_schema = false;  ///< the log's schema text equals this binary's
};

/// The channel `topic` of the log at `path` (for messages). Throws InputError naming the path
/// when it is missing and `required`, or is not ros1 with a ros1msg schema. `spec` (may be
/// nullptr) is this binary's layout of the topic, to decode straight from the bytes.
InChannel open_channel(const recorder::McapReader& reader, const std::string& path, const std::string& topic,
                       const recorder::MessageSpec* spec, bool required);

/// Decodes a message into `value`: straight from the bytes when the log's schema is this
/// binary's (the common case: no generic DecodedMessage), through the schema decoder otherwise
/// (and for the error message when the bytes do not fit the layout). InputError names the path
/// and the log time.
template <class T, class V>
void decode_message_into(const InChannel& c, const recorder::MessageView& m, V visit, const std::string& path,
                         T& value) {
  if (c.same_schema && decode_own_layout(m.data, m.size, value, visit)) return;
  value = T{};
  try {
    const recorder::DecodedMessage d = c.decoder->decode(m.data, m.size);
    decode(d, value, visit, c.info->topic);
  } catch (const InputError& e) {
    throw InputError(path + ": message at log time " + std::to_string(m.log_time_ns) + " ns: " + e.what());
  }
}

/// The metadata record called `name`, or nullptr.
const recorder::MetadataRecord* find_metadata(const std::vector<recorder::MetadataRecord>& metadata,
                                              const std::string& name);

/// The parameter schema version of a log's "params" (metadata "param_schema", "version"); 0 when
/// the log has no such record (written before versions). Throws InputError naming the path when
/// the version is not a non-negative integer, or is newer than this build's kParamSchemaVersion
/// (this build cannot know what such parameters mean).
int param_schema_version(const std::vector<recorder::MetadataRecord>& metadata, const std::string& path);

/// A log's parameters as this build reads them.
struct LogParams {
  ParamSet params;                 ///< the "params" record (sources "PATH (params metadata)"), migrated
  int schema_version = 0;          ///< the log's parameter schema version
  bool migrated = false;           ///< schema_version is older than this build's: read through migrations
  std::vector<std::string> notes;  ///< what migrate_params() changed, one line each
};

/// The "params" record of a log rebuilt as a ParamSet and brought to this build's parameter
/// schema by migrate_params() (app/param_migrations.h). Throws InputError naming the path when
/// the record is missing or empty, or as param_schema_version() does.
LogParams read_log_params(const std::vector<recorder::MetadataRecord>& metadata, const std::string& path);

/// The scenario a log's walk ran (metadata "scenario", "effective_yaml": every override applied),
/// the text the walk plan is rebuilt from. Throws InputError naming the path when it is missing.
const std::string& log_scenario_yaml(const std::vector<recorder::MetadataRecord>& metadata, const std::string& path);

/// The robot model from the log's URDF attachment. Throws InputError naming the path when the
/// attachment is missing or does not parse.
RobotModel robot_model_from_log(recorder::McapReader& reader, const std::string& path);

/// What a log lacks for `biped replay` (and calib) to rebuild the controller and re-feed it:
/// each item names the record or channel, e.g. "metadata 'params'", "attachment 'robot.urdf'",
/// "messages on /sensors". Empty when nothing is missing. Reads the metadata and attachments
/// (their CRCs checked as `reader`'s options say); a damaged record is listed with why.
std::vector<std::string> missing_for_replay(recorder::McapReader& reader);

}  // namespace biped::app
