// Parameter declarations. A parameter struct names each of its fields once, in a visit member
// template: dotted key, allowed range, one-line doc (the unit comes from the key's suffix, or is
// given). Validation (here), binding to the parameter files, the default files themselves and
// `biped params` (app/, cli/) all come from that one list, so adding a parameter is one field
// with its default and one line in its struct's visit. This header is the machinery; it needs
// nothing beyond the standard library, so that the controller and the simulator can declare
// with it while the YAML stays in app/.
//
// In a struct (the const and non-const visits share one list):
//
//   template <class V> void visit(V& v) { visit_fields(*this, v); }
//   template <class V> void visit(V& v) const { visit_fields(*this, v); }
//   template <class P, class V> static void visit_fields(P& p, V& v) {
//     v("damping_nms_rad", p.damping_nms_rad, {1.0, 1e5}, "foot damping D_R of eq. (18)");
//     v("cog_position_gain", p.cog_position_gain, {0.0, 20.0}, "ZMP per COG error", params::Unit{"m/m"});
//     v("enabled", p.enabled, "the stabilizer on; false: the pattern's ZMP fed open loop");
//     v("stepper", p.stepper, params::OneOf{{"world_step", "quick_step"}}, "the ODE stepper");
//     v("off_plan_damping_nms_rad", p.off_plan_damping_nms_rad, {1.0, 1e5}, "D_R off the plan",
//       params::Inherits{"controller.stabilizer.damping_nms_rad"});  // a std::optional<double>
//     v.group("stabilizer", p.stabilizer, "Kajita's stabilizer");
//   }
//
// Numbers are double or int fields; std::optional<double> is a number or `inherit` (no value of
// its own: the key named by Inherits gives it). A field not listed is not a parameter (it is set
// by the code that builds the struct, e.g. a control period).
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace biped::params {

/// Allowed values of a number: [min, max], either end open.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  Range() = default;
  /// The closed interval [lo, hi].
  Range(double lo, double hi) : min(lo), max(hi) {}
  /// (lo, hi]: above lo, at most hi.
  static Range above(double lo, double hi) {
    Range r(lo, hi);
    r.min_open = true;
    return r;
  }
  /// False for NaN and infinities too.
  bool contains(double x) const {
    return (min_open ? x > min : x >= min) && (max_open ? x < max : x <= max) && x - x == 0.0;
  }
};

/// The unit of a key whose name carries none (a gain in m/m, a fraction of the sole).
struct Unit {
  const char* text;
};

/// What `inherit` means for an optional number: the dotted key whose value it then takes.
struct Inherits {
  const char* key;
};

/// The words a string parameter may take.
struct OneOf {
  std::vector<std::string> words;
};

/// The unit named by a key's suffix ("_m" m, "_nms_rad" N m s/rad, "_1_s" 1/s, ...); "" when
/// the name has none of the suffixes listed in param_schema.cpp.
std::string unit_from_name(const std::string& name);

/// The kind of a declared field's value.
enum class Kind { kNumber, kInteger, kOptionalNumber, kBool, kWord };

/// The kind of a field of type T (double, int, std::optional<double>, bool, std::string).
template <class T>
constexpr Kind kind_of() {
  using U = std::remove_cv_t<T>;
  if constexpr (std::is_same_v<U, bool>)
    return Kind::kBool;
  else if constexpr (std::is_same_v<U, std::string>)
    return Kind::kWord;
  else if constexpr (std::is_same_v<U, int>)
    return Kind::kInteger;
  else if constexpr (std::is_same_v<U, std::optional<double>>)
    return Kind::kOptionalNumber;
  else
    return Kind::kNumber;
}

/// What a visit tells about one field besides its value.
struct FieldInfo {
  std::string key;                   ///< full dotted key, e.g. "controller.stabilizer.damping_nms_rad"
  const char* doc = "";              ///< one-line doc
  std::string unit;                  ///< unit ("m", "N m s/rad"); "" when none
  Range range;                       ///< numbers
  const char* inherits = nullptr;    ///< optional numbers: the key `inherit` takes the value of
  std::vector<std::string> choices;  ///< strings: the allowed words
};

/// The start of a nested group in a visit (its fields follow, keys prefixed by `key` + ".").
struct GroupInfo {
  std::string key;
  const char* doc = "";
};

/// Drives a struct's visit: for each declared field calls fn(const FieldInfo&, field&) (field
/// const when the struct is), and fn(const GroupInfo&) at the start of each group when fn takes
/// it. Keys are `prefix.name` (just `name` for an empty prefix).
template <class Fn>
class Visitor {
 public:
  Visitor(std::string prefix, Fn& fn) : prefix_(std::move(prefix)), fn_(fn) {}

  /// A number (double, int or std::optional<double>) in `range`.
  template <class T>
  void operator()(const char* name, T& field, Range range, const char* doc) {
    number(name, field, range, doc, nullptr, nullptr);
  }
  template <class T>
  void operator()(const char* name, T& field, Range range, const char* doc, Unit unit) {
    number(name, field, range, doc, unit.text, nullptr);
  }
  /// An optional number: `inherit` takes the value of `inherits.key`.
  template <class T>
  void operator()(const char* name, T& field, Range range, const char* doc, Inherits inherits) {
    static_assert(std::is_same_v<std::remove_const_t<T>, std::optional<double>>,
                  "Inherits is for optional numbers");
    number(name, field, range, doc, nullptr, inherits.key);
  }
  /// A switch.
  template <class T>
  void operator()(const char* name, T& field, const char* doc) {
    static_assert(std::is_same_v<std::remove_const_t<T>, bool>, "a field without a range is a bool");
    FieldInfo i = info(name, doc, nullptr);
    fn_(static_cast<const FieldInfo&>(i), field);
  }
  /// A word among `choices`.
  template <class T>
  void operator()(const char* name, T& field, const OneOf& choices, const char* doc) {
    static_assert(std::is_same_v<std::remove_const_t<T>, std::string>, "OneOf is for strings");
    FieldInfo i = info(name, doc, nullptr);
    i.choices = choices.words;
    fn_(static_cast<const FieldInfo&>(i), field);
  }
  /// A nested parameter struct (it has a visit of its own).
  template <class P>
  void group(const char* name, P& p, const char* doc) {
    const std::string key = join(name);
    if constexpr (std::is_invocable_v<Fn&, const GroupInfo&>) fn_(GroupInfo{key, doc});
    Visitor<Fn> sub(key, fn_);
    p.visit(sub);
  }

 private:
  std::string join(const char* name) const {
    return prefix_.empty() ? std::string(name) : prefix_ + "." + name;
  }
  FieldInfo info(const char* name, const char* doc, const char* unit) const {
    FieldInfo i;
    i.key = join(name);
    i.doc = doc;
    i.unit = unit != nullptr ? std::string(unit) : unit_from_name(name);
    return i;
  }
  template <class T>
  void number(const char* name, T& field, Range range, const char* doc, const char* unit,
              const char* inherits) {
    using U = std::remove_const_t<T>;
    static_assert(
        std::is_same_v<U, double> || std::is_same_v<U, int> || std::is_same_v<U, std::optional<double>>,
        "a number is a double, an int or a std::optional<double>");
    FieldInfo i = info(name, doc, unit);
    i.range = range;
    i.inherits = inherits;
    fn_(static_cast<const FieldInfo&>(i), field);
  }

  std::string prefix_;
  Fn& fn_;
};

/// Visits `p` (a parameter struct, const or not) with fn, keys under `prefix`.
template <class P, class Fn>
void visit(P& p, const std::string& prefix, Fn&& fn) {
  Visitor<std::remove_reference_t<Fn>> v(prefix, fn);
  p.visit(v);
}

// ---- validation ---------------------------------------------------------------------------

/// What a field accepts, for messages and docs: "a number in [1, 100000]", "an integer in
/// [1, 12]", "a number in (0, 0.3] or inherit (= controller.stabilizer.damping_nms_rad)", "true
/// or false", "one of world_step | quick_step".
std::string allowed_text(const FieldInfo& info, Kind kind);

/// Shortest text that reads back as exactly `value`, in fixed notation while that is at most 12
/// characters ("0.1", "0.000001", "100000", "1e+20").
std::string number_text(double value);

/// Throw biped::InputError "KEY = VALUE: expected ALLOWED" when the value is outside the field's
/// declaration.
void check_field(const FieldInfo& info, double value);
void check_field(const FieldInfo& info, int value);
void check_field(const FieldInfo& info, const std::optional<double>& value);
void check_field(const FieldInfo& info, const std::string& value);
inline void check_field(const FieldInfo&, bool) {}

/// Checks every declared field of `p` against its declaration (keys under `prefix`); throws
/// biped::InputError naming the first bad key, its value and what it accepts.
template <class P>
void check(const P& p, const std::string& prefix) {
  visit(p, prefix, [](const FieldInfo& i, const auto& value) { check_field(i, value); });
}

// ---- description (docs, default files) ----------------------------------------------------

/// One line of a struct's description: a group or a field, in declaration order.
struct Description {
  bool group = false;
  std::string key;  ///< full dotted key
  std::string doc;  ///< one-line doc
  Kind kind = Kind::kNumber;
  std::string unit;        ///< "" when none
  std::string allowed;     ///< allowed_text()
  std::string value_text;  ///< the value as YAML text ("0.79", "4", "true", "world_step", "inherit")
  std::string inherits;    ///< optional numbers: the key `inherit` takes the value of
};

/// A value as the parameter files write it: numbers shortest and with a decimal point when
/// they are doubles ("0.79", "200000.0", "0.00001"), ints as integers, "true" / "false", words
/// as they are, an empty optional as `inherit`.
std::string value_text(double value);
std::string value_text(int value);
std::string value_text(bool value);
std::string value_text(const std::string& value);
std::string value_text(const std::optional<double>& value);
std::string value_text(const char*) = delete;  // would convert to bool

/// The word that gives an optional number no value of its own.
inline constexpr const char* kInherit = "inherit";

namespace detail {
struct Collect {
  std::vector<Description>& out;
  void operator()(const GroupInfo& g) {
    Description d;
    d.group = true;
    d.key = g.key;
    d.doc = g.doc;
    out.push_back(std::move(d));
  }
  template <class T>
  void operator()(const FieldInfo& i, const T& value) {
    Description d;
    d.key = i.key;
    d.doc = i.doc;
    d.kind = kind_of<T>();
    d.unit = i.unit;
    d.allowed = allowed_text(i, d.kind);
    d.value_text = value_text(value);
    if (i.inherits != nullptr) d.inherits = i.inherits;
    out.push_back(std::move(d));
  }
};
}  // namespace detail

/// The description of `p` (usually default-constructed: the values are the defaults), keys
/// under `prefix`, groups and fields in declaration order.
template <class P>
std::vector<Description> describe(const P& p, const std::string& prefix) {
  std::vector<Description> out;
  detail::Collect collect{out};
  visit(p, prefix, collect);
  return out;
}

}  // namespace biped::params
