// A walk log (MCAP written by `biped walk`) read into memory for plotting: every message of the
// plotted channels decoded generically by field name into columns, the metadata records, the
// URDF attachment. Knows topic and field names, not the structs that produced them, so a log
// from another build plots as long as the fields a figure needs are there.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace biped::plot {

/// What a figure needs and the log lacks: a channel, a field of a channel, an attachment or a
/// metadata record. Thrown by the accessors below; the figure writer turns it into "skipped".
class MissingData : public std::runtime_error {
 public:
  /// `what_missing` names it, e.g. "channel /truth" or "field 'zmp_m' of channel /truth";
  /// `run` the label of the log that lacks it ("" when not known).
  explicit MissingData(const std::string& what_missing, const std::string& run = "")
      : std::runtime_error(what_missing), missing_(what_missing), run_(run) {}
  /// The name of what is missing.
  const std::string& missing() const { return missing_; }
  /// Label of the log that lacks it ("" when not known).
  const std::string& run() const { return run_; }

 private:
  std::string missing_;
  std::string run_;
};

/// One field of a channel over time: `width` numbers per message, row-major.
struct FieldColumn {
  std::size_t width = 1;       ///< elements per message (1 for scalars)
  std::string unit;            ///< from the schema's "# unit:" comment ("" if none)
  std::vector<double> values;  ///< message i, element j at values[i * width + j]
};

/// Every message of one channel, decoded.
struct ChannelData {
  std::string topic;                          ///< e.g. "/controller"
  std::vector<double> t_s;                    ///< log time of each message, s (ns / 1e9)
  std::map<std::string, FieldColumn> fields;  ///< by field name

  /// Number of messages.
  std::size_t size() const { return t_s.size(); }
  /// True when the channel has the field.
  bool has(const std::string& field) const { return fields.count(field) != 0; }
  /// The field; throws MissingData naming field and channel when absent.
  const FieldColumn& field(const std::string& name) const;
  /// Element `index` of the field in every message (size() values); throws MissingData when
  /// the field is absent or narrower than index + 1.
  std::vector<double> column(const std::string& name, std::size_t index = 0) const;
  /// Element `index` of the field in message `row` (no checks beyond the field lookup).
  double at(const std::string& name, std::size_t row, std::size_t index = 0) const;
  /// Index of the message whose time is nearest t_s (the earlier one on a tie); requires size() > 0.
  std::size_t nearest(double t_s) const;
};

/// One controller event (channel /events), see controller/telemetry.h for the meaning.
struct LoggedEvent {
  double t_s = 0.0;                 ///< time of the event, s
  int foot = 0;                     ///< 0 right, 1 left
  int kind = 0;                     ///< EventKind: 0 lift_off, 1 landing, 2 horizontal_contact,
                                    ///< 3 horizontal_release, 4 early_landing, 5 late_landing
  int axis = -1;                    ///< 0 x, 1 y, 2 z for contacts, -1 otherwise
  double value = 0.0;               ///< displacement (m) or force (N) at detection
  std::array<double, 3> position_m{};  ///< sole position at the event (world), m
  std::array<double, 3> target_m{};    ///< landing target after the event (world), m
};

/// Event kind names, indexed by LoggedEvent::kind ("unknown" outside 0..5).
const char* event_kind_label(int kind);

/// The transforms of a log's /tf_static and /tf channels (tf2_msgs/TFMessage), as logged: each
/// frame's pose in its parent frame (x y z, quaternion x y z w).
struct TfLog {
  std::vector<std::string> frames;   ///< every child frame, in the order first seen
  std::vector<std::string> parents;  ///< the parent frame of each (the last one seen)
  /// /tf_static: the latest pose of each frame (`has_static` false when it has none).
  std::vector<std::array<double, 7>> static_pose;
  std::vector<bool> has_static;
  std::vector<double> t_s;  ///< log time of each /tf message, s, in order
  /// Per /tf message: (index in frames, pose) of each transform it holds.
  std::vector<std::vector<std::pair<std::size_t, std::array<double, 7>>>> poses;

  /// Index of `frame` in frames, -1 when absent.
  int frame_index(const std::string& frame) const;
  /// Index of the /tf message whose time is nearest t_s (the earlier on a tie); requires t_s not empty.
  std::size_t nearest(double t) const;
};

/// A walk log in memory.
struct WalkLog {
  std::string path;   ///< the file read
  std::string label;  ///< how figures name this run (see default_run_labels)
  std::map<std::string, ChannelData> channels;                          ///< by topic
  std::map<std::string, std::map<std::string, std::string>> metadata;  ///< by record name
  std::optional<std::string> urdf_xml;  ///< the "robot.urdf" attachment, if present
  TfLog tf;                             ///< /tf and /tf_static (empty when the log has neither)
  std::vector<std::string> warnings;    ///< reader warnings (truncated tail, ...)

  /// The channel on `topic`; throws MissingData("channel TOPIC") when the log lacks it or it
  /// holds no message.
  const ChannelData& channel(const std::string& topic) const;
  /// True when channel(topic) would succeed.
  bool has_channel(const std::string& topic) const;
  /// The events of /events in time order; throws MissingData when the channel is absent (a
  /// present channel without messages gives an empty list).
  std::vector<LoggedEvent> events() const;
  /// Value of metadata record `record`, key `key`, or nullopt.
  std::optional<std::string> meta(const std::string& record, const std::string& key) const;
};

/// Flat topics decoded by read_walk_log into `channels` (the others, e.g. /command, are not
/// needed by any figure); /tf and /tf_static go to `tf`.
const std::vector<std::string>& plotted_topics();

/// Reads `path`. Throws biped::InputError naming the path for a missing file, a file that is not
/// MCAP, or a message that does not decode; a missing channel is not an error here.
WalkLog read_walk_log(const std::string& path);

/// Labels for several runs: the log's folder name when the file is called walk.mcap, else its
/// stem; the whole path when two labels would be equal.
std::vector<std::string> default_run_labels(const std::vector<std::string>& paths);

}  // namespace biped::plot
