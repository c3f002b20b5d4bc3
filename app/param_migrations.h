// The parameter schema of logs: the version this build writes, and the explicit steps that bring
// an older log's parameters to it (replay and calib read a log's parameters through them). A
// log of this build's version is read as it is and replays bit for bit with the build that wrote
// it; an older one is read with the values that reproduce what its build did as far as the
// parameters can say, which makes its replay a what-if replay: the code changed too, and
// bit-exactness is not expected across builds.
#pragma once

#include <string>
#include <vector>

#include "app/config.h"

namespace biped::app {

/// The parameter schema version this build writes into its logs (metadata record
/// "param_schema", key "version"; a log without it is version 0). It goes up by one, with a
/// step in param_migrations(), whenever an older log would otherwise be read differently from
/// how its build read it: a key added whose default changes what the controller does, a
/// default changed, a key renamed or removed, a value whose meaning changes. A key added with a
/// default that keeps the older behaviour needs no step: a log without it gets the default.
inline constexpr int kParamSchemaVersion = 9;

/// A key a version added (or whose default it changed): a log of an older version without it
/// gets `value`, the setting that reproduces what the older builds did.
struct KeyAdded {
  std::string key;
  std::string value;  ///< YAML text
};

/// A value whose meaning a version changed: an older log's number `old_number` of `key` is
/// read as `new_value`.
struct ValueRewritten {
  std::string key;
  double old_number = 0.0;
  std::string new_value;  ///< YAML text
  std::string meant;      ///< what the old value meant, for the note
};

/// A key a version renamed (moved to another group): an older log's `from` is read as `to`, with
/// the same value (no note).
struct KeyRenamed {
  std::string from;
  std::string to;
};

/// A key a version removed: an older log's value of it is dropped. Under `same_as` the older
/// build did what this one does (no note); any other value is noted with `now`.
struct KeyRemoved {
  std::string key;
  std::string same_as;  ///< YAML text
  std::string now;      ///< what this build does instead, for the note
};

/// The step from parameter schema version `from` to `from + 1`.
struct ParamMigration {
  int from = 0;
  std::string summary;          ///< what the version changed
  std::vector<KeyAdded> added;  ///< in the order they were added
  std::vector<ValueRewritten> rewritten;
  std::vector<KeyRenamed> renamed;  ///< applied first
  std::vector<KeyRemoved> removed;  ///< applied last
};

/// Every step, in order: param_migrations()[i].from == i, the last one ends at
/// kParamSchemaVersion.
const std::vector<ParamMigration>& param_migrations();

/// Brings the parameters of a log of schema version `version` to this build's: every step from
/// `version` on in order (its renamed keys moved, its rewritten values replaced, its added keys the
/// log lacks added with their value, its removed keys dropped), then every declared `controller.*` key the log still lacks gets its declared
/// default (a key added with a default that keeps the older behaviour; the simulator's keys are
/// not added: the simulator does not run in a replay). Returns one note per change, in that
/// order: "LOG_PATH: parameter KEY ...". Throws InputError naming `log_path` when `version` is
/// negative or newer than this build's.
std::vector<std::string> migrate_params(ParamSet& params, int version, const std::string& log_path);

}  // namespace biped::app
