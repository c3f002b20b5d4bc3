// Parameters of a run: the flat set of dotted keys loaded from data/params/*.yaml, overridden
// by a scenario's `params:` section and by `--set key=value`, and read by typed getters that
// the binders (params.cpp) use to fill the plain parameter structs of each library.
//
// Values are kept as YAML text (numbers exactly as written), so a log's metadata rebuilds the
// same ParamSet bit for bit and every error can quote the value and where it came from.
#pragma once

#include <array>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace biped::app {

/// One dotted key with its value and origin: a parameter entry, a scenario `params:` item or a
/// `--set` argument.
struct ParamEntry {
  std::string key;         ///< dotted key, e.g. "controller.stabilizer.k"
  std::string value_text;  ///< the value as YAML flow text: `0.25`, `true`, `left`, `[1, 2, 3]`
  /// Where the value came from, used as the prefix of error messages:
  /// "data/params/controller.yaml:12", "data/scenarios/flat.yaml:20 (scenario params)" or "--set".
  std::string source;

  bool operator==(const ParamEntry& other) const {
    return key == other.key && value_text == other.value_text && source == other.source;
  }
};

/// A `--set key=value` argument (source "--set").
using SetArg = ParamEntry;

/// Parses the text of one `--set` argument ("walk.steps=4"): splits at the first '=' and trims
/// blanks around the key. Throws InputError on a missing '=', an empty key, a key that is not
/// dotted identifiers ([A-Za-z0-9_] components), or an empty value.
SetArg parse_set_argument(const std::string& argument);
/// parse_set_argument of each `--set` argument, in order.
std::vector<SetArg> parse_set_arguments(const std::vector<std::string>& arguments);

/// The YAML type of a parameter value; an override must keep the type of the default.
enum class ParamKind { kNumber, kBool, kString, kList };

/// Name of a kind for messages: "a number", "true or false", "a string", "a list".
const char* param_kind_name(ParamKind kind);

/// A flat, ordered (by key) set of parameters. Keys are defined by the parameter files; overrides
/// may only change the value of a known key, keeping its type. The getters record which keys
/// were read (see unused_keys()), so one ParamSet must not be read from two threads at once.
class ParamSet {
 public:
  /// Adds a new key. Throws InputError when the key exists (the message names both sources), when
  /// the key is not dotted identifiers, or when the value text is not a scalar or a flat list of
  /// scalars.
  void add(const std::string& key, const std::string& value_text, const std::string& source);

  /// Replaces the value of a known key. Throws InputError for an unknown key (suggesting the
  /// closest known key) or a value whose type differs from the current one (number, bool, string,
  /// list; lists must keep their length and element types). A number and the word `inherit` (an
  /// optional number's "no value of its own", base/param_schema.h) may replace each other;
  /// the binder says whether the key takes it. The message starts with `source`.
  void override(const std::string& key, const std::string& value_text, const std::string& source);

  /// override() for each entry, in order.
  void apply(const std::vector<ParamEntry>& overrides);

  /// Moves the value of `from` to the new key `to` (absent so far), its source followed by
  /// `note`. Throws InputError when `from` is absent.
  void rename(const std::string& from, const std::string& to, const std::string& note);

  /// Removes a key and its value. Throws InputError when it is absent.
  void remove(const std::string& key);

  /// True when the key is defined.
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  /// Number of keys.
  std::size_t size() const { return values_.size(); }
  /// The value text of a key (YAML flow text). Throws InputError when absent.
  const std::string& value_text(const std::string& key) const;
  /// The source of a key's current value. Throws InputError when absent.
  const std::string& source(const std::string& key) const;
  /// The kind of a key's value. Throws InputError when absent.
  ParamKind kind(const std::string& key) const;

  // Typed getters. Each throws InputError when the key is absent, has the wrong type or is out
  // of range, with a message "SOURCE: KEY = VALUE: expected ...". Each marks the key as used.

  /// A finite number in [min, max].
  double get_double(const std::string& key, double min = -std::numeric_limits<double>::max(),
                    double max = std::numeric_limits<double>::max()) const;
  /// An integer (written without a decimal point or exponent) in [min, max].
  int get_int(const std::string& key, int min = std::numeric_limits<int>::min(),
              int max = std::numeric_limits<int>::max()) const;
  /// `true` or `false`.
  bool get_bool(const std::string& key) const;
  /// Any string (a number or a bool is not a string).
  std::string get_string(const std::string& key) const;
  /// A string among `allowed`.
  std::string get_enum(const std::string& key, std::initializer_list<const char*> allowed) const;
  /// A list of exactly n finite numbers, each in [min, max].
  std::vector<double> get_doubles(const std::string& key, std::size_t n,
                                  double min = -std::numeric_limits<double>::max(),
                                  double max = std::numeric_limits<double>::max()) const;
  /// A list of exactly N finite numbers, each in [min, max].
  template <std::size_t N>
  std::array<double, N> get_doubles(const std::string& key,
                                    double min = -std::numeric_limits<double>::max(),
                                    double max = std::numeric_limits<double>::max()) const {
    const std::vector<double> v = get_doubles(key, N, min, max);
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = v[i];
    return out;
  }

  /// Keys no getter has read yet, in key order: after binding, a non-empty list means a
  /// parameter file defines a key nothing uses (most likely a typo).
  std::vector<std::string> unused_keys() const;

  /// Every key with its current value and source, in key order (for log metadata).
  std::vector<ParamEntry> entries() const;
  /// A flat YAML mapping `key: value  # source`, one line per key, in key order (for humans and
  /// logs; parse_param_text() of it gives the same keys and values).
  std::string to_yaml() const;

  /// Same keys, values and sources.
  bool operator==(const ParamSet& other) const;
  bool operator!=(const ParamSet& other) const { return !(*this == other); }

 private:
  struct Value {
    std::string text;
    std::string source;
    ParamKind kind = ParamKind::kString;
    std::vector<ParamKind> item_kinds;  ///< for lists
    std::vector<std::string> items;     ///< for lists: the scalar text of each item
    std::string scalar;                 ///< for scalars: the text without quotes
  };
  const Value& find(const std::string& key) const;
  static Value parse_value(const std::string& key, const std::string& value_text,
                           const std::string& source);

  std::map<std::string, Value> values_;
  mutable std::set<std::string> used_;
};

/// Rebuilds a ParamSet from entries() (e.g. read back from a log): same keys, values, sources.
ParamSet from_entries(const std::vector<ParamEntry>& entries);

/// Parses one parameter file's text: nested mappings whose leaves are scalars or flow lists of
/// scalars, flattened into dotted keys; sources are "SOURCE_NAME:LINE". A key defined twice
/// (also through two spellings: `a.b:` and `a: {b:}`) is an error naming both lines.
ParamSet parse_param_text(const std::string& yaml_text, const std::string& source_name);

/// Loads every `*.yaml` file of `dir` in sorted file-name order into one ParamSet; sources are
/// "DIR/FILE.yaml:LINE". A key defined in two files is an InputError naming both. A missing or
/// unreadable folder or file, or unparsable YAML, is an InputError.
ParamSet load_param_files(const std::string& dir);

/// The project's data folder. For an installed program, the folder BIPED_INSTALL_DATA_REL
/// (compile definition, e.g. "../share/biped/data") relative to the running executable's
/// directory, when it exists and holds params/; otherwise the compile definition BIPED_DATA_DIR
/// (the source tree's data/) when the build defines it, else "data" (relative to the current
/// directory).
std::string project_data_dir();

/// Levenshtein distance between two strings (for "did you mean" suggestions).
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The candidate closest to `word` by edit distance when it is close enough to be a plausible
/// typo (distance <= max(2, |word| / 3)), else "". Ties go to the first candidate.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

/// Shortest text that reads back as exactly `value` ("0.1", "1e-06", "3").
std::string format_double(double value);

/// Helpers shared by the loaders of this folder (config.cpp, scenario.cpp); yaml-cpp stays out
/// of the public headers.
namespace detail {

/// Parses YAML text; a syntax error is an InputError "SOURCE_NAME:LINE: invalid YAML: ...".
YAML::Node parse_yaml(const std::string& yaml_text, const std::string& source_name);

/// A scalar or a flow list of scalars as canonical YAML flow text: plain scalars as written,
/// quoted scalars double-quoted when they would otherwise read back as something else, lists
/// as "[a, b, c]". Throws InputError ("WHERE: KEY: expected ...") for maps, nested lists, nulls.
std::string flow_text(const YAML::Node& node, const std::string& key, const std::string& where);

/// Flattens a mapping into dotted entries (prefix "" for the top level), in document order;
/// each entry's source is "SOURCE_NAME:LINE" + suffix. Duplicate keys, including through two
/// spellings, are InputErrors naming both lines.
std::vector<ParamEntry> flatten(const YAML::Node& map, const std::string& prefix,
                                const std::string& source_name, const std::string& suffix);

/// A plain scalar that is a finite number (YAML 1.2 core syntax).
bool scalar_number(const YAML::Node& node, double* out);
/// A plain scalar written as an integer ([-+]?[0-9]+) that fits a long long.
bool scalar_integer(const YAML::Node& node, long long* out);
/// A scalar that is a string (quoted, or plain and neither a number, a bool nor a null).
bool scalar_string(const YAML::Node& node, std::string* out);
/// Short text of any node for messages: a scalar as written, collections in flow style.
std::string node_text(const YAML::Node& node);

/// Line (1-based) of a node in its document.
int line_of(const YAML::Node& node);

/// True for dotted identifiers: non-empty components of [A-Za-z0-9_], separated by '.'.
bool is_dotted_key(const std::string& key);

}  // namespace detail

}  // namespace biped::app
