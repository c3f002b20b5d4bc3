// Deterministic replay of a walk log: rebuilds the walking controller from the log alone (the
// "params" metadata, the scenario's effective YAML for the walk plan, the URDF attachment),
// re-feeds every /sensors frame in log order and compares every output (/command, /controller
// and the /events of the same tick) with the logged one, bit for bit. With parameter overrides,
// or for a log whose parameters are of an older schema version (read through the migrations of
// app/param_migrations.h: another build, bit-exactness not expected), it is a what-if replay
// (open loop: the logged sensors are re-fed whatever the new outputs are) that can write the new
// outputs to a new log and summarises what changed.
//
// Reading is streamed through the recorder's reader (one group of chunks at a time) and the new
// log is written while replaying, so memory stays bounded whatever the log's length (only the
// events, a few per step, are kept for the summary).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/config.h"

namespace biped::replay {

/// What to replay.
struct ReplayOptions {
  std::string log_path;            ///< MCAP log written by `biped walk`
  /// Overrides, applied after the log's own parameters: parameter keys (e.g.
  /// "controller.stabilizer.cog_position_gain") or scenario keys (e.g. "walk.single_support_s",
  /// which change the walk plan). Non-empty: a what-if replay.
  std::vector<app::SetArg> sets;
  std::string out_path;            ///< new MCAP log with the replayed outputs; empty: none
  /// Stop at the first output that differs (the result then counts the ticks up to it); not in
  /// a what-if replay, which summarises every tick.
  bool stop_at_first_divergence = false;

  /// Throws biped::InputError when log_path is empty or out_path equals log_path.
  void validate() const;
};

/// The first output that differs from the log.
struct Divergence {
  bool found = false;
  std::uint64_t tick = 0;   ///< index of the /sensors frame (0-based, = control tick of the walk)
  double time_s = 0.0;      ///< log time of that tick, s (simulated time)
  std::string channel;      ///< "/command", "/controller" or "/events"
  /// Field with the array index, e.g. "q_des_rad[3]"; for events "event[1].t_s", or "count"
  /// when the number of events (or of messages) of the tick differs.
  std::string field;
  std::string logged;       ///< logged value, 17 significant digits ("nan", "inf"), or text
  std::string replayed;     ///< replayed value, same format
};

/// Damage in the log's /sensors tick sequence (tick k is at k x 5 ms): the replay stops there,
/// since a controller re-fed across missing frames diverges for that reason alone.
struct Gap {
  bool found = false;
  bool duplicate = false;        ///< a frame at or before the previous one's time (else missing frames)
  std::uint64_t first_tick = 0;  ///< first missing tick (duplicate: the repeated tick)
  std::uint64_t last_tick = 0;   ///< last missing tick
  double first_s = 0.0;          ///< log time of first_tick, s
  double last_s = 0.0;           ///< log time of last_tick, s
};

/// A matched event whose time changed (events are matched per (kind, foot) in order).
struct EventShift {
  int kind = 0;             ///< controller::EventKind
  int foot = 0;             ///< Foot index
  double old_t_s = 0.0;     ///< time in the log, s
  double new_t_s = 0.0;     ///< time in the replay, s
};

/// An event present on one side only.
struct EventOnly {
  int kind = 0;
  int foot = 0;
  double t_s = 0.0;
};

/// Largest change of one field (over time and array elements).
struct FieldChange {
  std::string channel;      ///< "/controller" or "/command"
  std::string field;        ///< field name without index, e.g. "desired_zmp_m"
  std::string unit;         ///< unit of the field ("m", "rad"; empty when unitless)
  bool array = false;       ///< the field is an array (element is meaningful)
  std::size_t element = 0;  ///< array element of the largest change (0 for scalars)
  double max_abs_diff = 0.0;  ///< largest |replayed - logged| (inf when one side is NaN), field unit
  double time_s = 0.0;        ///< log time of the largest change, s
  std::uint64_t changed_ticks = 0;  ///< ticks on which any element differs
  double first_time_s = -1.0;       ///< first time any element differs, s (-1: never)
};

/// What a replay found.
struct ReplayResult {
  std::string log_path;
  /// Sets were given, or the log's parameters are of an older schema version (migrated): the
  /// outputs are compared and summarised, but a difference is no failure.
  bool what_if = false;
  std::uint64_t ticks = 0;         ///< /sensors frames replayed
  std::uint64_t log_ticks = 0;     ///< /sensors frames in the log (from its statistics)
  bool identical = true;           ///< every compared output matched bit for bit
  Divergence first_divergence;
  /// The first gap (or repeated frame) of /sensors; the replay stopped before it.
  Gap gap;
  /// The log has no valid summary (a killed recording): it was read by a scan, and it holds the
  /// walk only up to its last complete chunk.
  bool truncated = false;
  std::string truncation_note;     ///< why (the reader's scan reason) and how far it got
  std::uint64_t divergent_ticks = 0;  ///< ticks with at least one differing output
  /// Build identity: true when the log's "build" metadata (version, git revision, compiler)
  /// equals this binary's, so bit-exact replay is expected.
  bool same_build = false;
  std::string build_note;          ///< one line about the log's build versus this binary's
  int param_schema_version = 0;    ///< of the log's parameters (0: written before versions)
  bool params_migrated = false;    ///< older than this build's: read through app/param_migrations.h
  std::string params_note;         ///< one line when migrated, empty otherwise
  std::vector<std::string> warnings;  ///< e.g. a --set key the controller does not read
  double simulated_s = 0.0;        ///< simulated time replayed, s (ticks x control period)
  double wall_s = 0.0;             ///< wall time of the replay loop, s
  double speed = 0.0;              ///< simulated s per wall s
  // What-if summary (filled in every mode; empty when nothing changed).
  std::vector<EventShift> moved_events;   ///< in log time order
  std::vector<EventOnly> added_events;    ///< in the replay only
  std::vector<EventOnly> removed_events;  ///< in the log only
  std::uint64_t logged_event_count = 0, replayed_event_count = 0;
  /// Largest changes of the key fields (desired_zmp_m, ref_zmp_m, sole_command_m, q_des_rad),
  /// always listed, then up to five other /controller fields with the largest change.
  std::vector<FieldChange> key_changes;
  std::size_t changed_fields = 0;  ///< /controller and /command fields (array elements) that changed
  std::string out_path;            ///< the log written, empty if none
  std::uint64_t messages_written = 0;
};

/// Replays a log. Throws biped::InputError naming the file for a missing or non-MCAP file, a
/// log without the "params" or "scenario" metadata or the URDF attachment, parameters of a newer
/// schema version than this build's, damaged metadata or
/// attachments (data section CRC), a channel missing, a log without /sensors messages, a
/// message that does not decode, or a bad --set.
ReplayResult replay_log(const ReplayOptions& options);

/// The text `biped replay` prints: "bit-identical over N ticks" or the first divergence, the
/// gap or truncation, the build note, the what-if summary and the replay speed.
std::string format_replay(const ReplayResult& result);

/// Exit code of `biped replay`: 4 diverged (plain replay), 5 the log is incomplete (a gap or a
/// repeated frame in /sensors, or a truncated log) and matched up to where it stops, else 0.
int replay_exit_code(const ReplayResult& result);

/// This binary's build identity as written in logs' "build" metadata (version, git_revision,
/// compiler).
std::string build_identity();

}  // namespace biped::replay
