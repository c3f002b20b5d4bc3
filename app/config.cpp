#include "app/config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <system_error>

#include "base/input_error.h"
#include "base/param_schema.h"

namespace biped::app {

namespace {

bool is_ident_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string trim(const std::string& s) {
  const char* blanks = " \t\r\n";
  const std::size_t b = s.find_first_not_of(blanks);
  if (b == std::string::npos) return "";
  const std::size_t e = s.find_last_not_of(blanks);
  return s.substr(b, e - b + 1);
}

std::string lower(std::string s) {
  for (char& c : s) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return s;
}

/// YAML 1.2 core-schema integers: [-+]?[0-9]+.
bool is_integer_text(const std::string& s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i) {
    if (!is_digit(s[i])) return false;
  }
  return true;
}

/// YAML 1.2 core-schema floats: [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?, plus the
/// special values .inf/-.inf/.nan (which are numbers, just not finite ones).
bool is_number_text(const std::string& s) {
  static const char* specials[] = {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF", "-.inf",
                                   "-.Inf", "-.INF", ".nan", ".NaN", ".NAN"};
  for (const char* sp : specials) {
    if (s == sp) return true;
  }
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  std::size_t int_digits = 0;
  while (i < s.size() && is_digit(s[i])) {
    ++i;
    ++int_digits;
  }
  std::size_t frac_digits = 0;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && is_digit(s[i])) {
      ++i;
      ++frac_digits;
    }
  }
  if (int_digits == 0 && frac_digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    std::size_t exp_digits = 0;
    while (i < s.size() && is_digit(s[i])) {
      ++i;
      ++exp_digits;
    }
    if (exp_digits == 0) return false;
  }
  return i == s.size();
}

bool is_bool_text(const std::string& s) {
  return s == "true" || s == "True" || s == "TRUE" || s == "false" || s == "False" ||
         s == "FALSE";
}

/// YAML 1.1 booleans that YAML 1.2 reads as strings: refused unquoted, they mean different
/// things to different readers.
bool is_ambiguous_bool_text(const std::string& s) {
  const std::string l = lower(s);
  return l == "yes" || l == "no" || l == "on" || l == "off";
}

bool is_null_text(const std::string& s) {
  return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL";
}

/// Kind of a scalar: quoted scalars are strings, plain ones are classified by their text.
ParamKind classify_scalar(const std::string& text, bool quoted) {
  if (quoted) return ParamKind::kString;
  if (is_number_text(text)) return ParamKind::kNumber;
  if (is_bool_text(text)) return ParamKind::kBool;
  return ParamKind::kString;
}

/// A string that reads back, unquoted, as the same string.
bool is_plain_safe_string(const std::string& s) {
  if (s.empty()) return false;
  const char c0 = s[0];
  if (!((c0 >= 'a' && c0 <= 'z') || (c0 >= 'A' && c0 <= 'Z') || c0 == '_' || c0 == '/' ||
        c0 == '.')) {
    return false;
  }
  for (char c : s) {
    if (!(is_ident_char(c) || c == '.' || c == '/' || c == '-' || c == '+')) return false;
  }
  return classify_scalar(s, false) == ParamKind::kString && !is_null_text(s) &&
         !is_ambiguous_bool_text(s);
}

std::string double_quoted(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          static const char* hex = "0123456789abcdef";
          out += "\\x";
          out += hex[c >> 4];
          out += hex[c & 15];
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  out += "\"";
  return out;
}

bool is_quoted(const YAML::Node& node) { return node.Tag() == "!"; }

/// Canonical text of one scalar node.
std::string scalar_flow_text(const YAML::Node& node, const std::string& key,
                             const std::string& where) {
  const std::string& s = node.Scalar();
  const bool quoted = is_quoted(node);
  if (!quoted && is_ambiguous_bool_text(s)) {
    throw InputError(where + ": " + key + " = " + s +
                     ": ambiguous; write true or false, or quote it as a string");
  }
  if (classify_scalar(s, quoted) != ParamKind::kString) return s;
  return is_plain_safe_string(s) ? s : double_quoted(s);
}

/// Parses a double from number text (sign, digits, .inf, .nan); false when not representable.
bool to_double(const std::string& text, double* out) {
  std::string s = text;
  if (!s.empty() && s[0] == '+') s.erase(0, 1);
  const std::string l = lower(s);
  if (l == ".inf" || l == "-.inf" || l == ".nan") return false;  // not finite
  double v = 0.0;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  const auto res = std::from_chars(first, last, v);
  if (res.ec != std::errc() || res.ptr != last || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

/// "a number in [min, max]", "a number >= min", ...; "a finite number" without bounds.
std::string describe_range(const std::string& what, double min, double max) {
  const bool has_min = min > -std::numeric_limits<double>::max();
  const bool has_max = max < std::numeric_limits<double>::max();
  std::string s = what;
  if (!has_min && !has_max) {
    const std::size_t sp = s.find(' ');
    return sp == std::string::npos ? s : s.substr(0, sp + 1) + "finite" + s.substr(sp);
  }
  if (has_min && has_max) {
    s += " in [" + format_double(min) + ", " + format_double(max) + "]";
  } else if (has_min) {
    s += " >= " + format_double(min);
  } else if (has_max) {
    s += " <= " + format_double(max);
  }
  return s;
}

std::string plural_kind(ParamKind k) {
  switch (k) {
    case ParamKind::kNumber: return "numbers";
    case ParamKind::kBool: return "bools";
    case ParamKind::kString: return "strings";
    case ParamKind::kList: return "lists";
  }
  return "values";
}

std::string singular_kind(ParamKind k) {
  switch (k) {
    case ParamKind::kNumber: return "number";
    case ParamKind::kBool: return "bool";
    case ParamKind::kString: return "string";
    case ParamKind::kList: return "list";
  }
  return "value";
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// detail

namespace detail {

int line_of(const YAML::Node& node) { return node.Mark().line + 1; }

bool scalar_number(const YAML::Node& node, double* out) {
  if (!node.IsScalar() || is_quoted(node) || !is_number_text(node.Scalar())) return false;
  return to_double(node.Scalar(), out);
}

bool scalar_integer(const YAML::Node& node, long long* out) {
  if (!node.IsScalar() || is_quoted(node) || !is_integer_text(node.Scalar())) return false;
  std::string s = node.Scalar();
  if (s[0] == '+') s.erase(0, 1);
  const auto res = std::from_chars(s.data(), s.data() + s.size(), *out);
  return res.ec == std::errc() && res.ptr == s.data() + s.size();
}

bool scalar_string(const YAML::Node& node, std::string* out) {
  if (!node.IsScalar()) return false;
  const std::string& s = node.Scalar();
  if (!is_quoted(node) && (classify_scalar(s, false) != ParamKind::kString || is_null_text(s) ||
                           is_ambiguous_bool_text(s))) {
    return false;
  }
  *out = s;
  return true;
}

std::string node_text(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "(nothing)";
  if (node.IsScalar()) return is_quoted(node) ? double_quoted(node.Scalar()) : node.Scalar();
  std::string out;
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) out += (out.empty() ? "" : ", ") + node_text(item);
    return "[" + out + "]";
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    out += (out.empty() ? "" : ", ") + node_text(it->first) + ": " + node_text(it->second);
  }
  return "{" + out + "}";
}

bool is_dotted_key(const std::string& key) {
  if (key.empty() || key.front() == '.' || key.back() == '.') return false;
  char prev = '.';
  for (char c : key) {
    if (c == '.') {
      if (prev == '.') return false;
    } else if (!is_ident_char(c)) {
      return false;
    }
    prev = c;
  }
  return true;
}

YAML::Node parse_yaml(const std::string& yaml_text, const std::string& source_name) {
  try {
    return YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source_name + ":" + std::to_string(e.mark.line + 1) +
                     ": invalid YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(source_name + ": invalid YAML: " + e.msg);
  }
}

std::string flow_text(const YAML::Node& node, const std::string& key, const std::string& where) {
  if (node.IsScalar()) return scalar_flow_text(node, key, where);
  if (node.IsSequence()) {
    std::string out = "[";
    std::size_t i = 0;
    for (const YAML::Node& item : node) {
      if (!item.IsScalar()) {
        throw InputError(where + ": " + key + "[" + std::to_string(i) +
                         "]: expected a scalar (lists may hold only numbers, bools or strings)");
      }
      if (i > 0) out += ", ";
      out += scalar_flow_text(item, key, where);
      ++i;
    }
    return out + "]";
  }
  if (node.IsMap()) {
    throw InputError(where + ": " + key + ": expected a scalar or a list of scalars, not a mapping");
  }
  throw InputError(where + ": " + key + ": missing value");
}

std::vector<ParamEntry> flatten(const YAML::Node& map, const std::string& prefix,
                                const std::string& source_name, const std::string& suffix) {
  std::vector<ParamEntry> out;
  std::map<std::string, int> seen;  // key -> line, for duplicates
  std::function<void(const YAML::Node&, const std::string&)> walk =
      [&](const YAML::Node& m, const std::string& pre) {
        for (auto it = m.begin(); it != m.end(); ++it) {
          const int line = line_of(it->first);
          const std::string where = source_name + ":" + std::to_string(line);
          if (!it->first.IsScalar()) {
            throw InputError(where + ": expected a key (a dotted name)");
          }
          const std::string key = pre.empty() ? it->first.Scalar() : pre + "." + it->first.Scalar();
          if (!is_dotted_key(key)) {
            throw InputError(where + ": '" + key +
                             "': a key is dotted names made of letters, digits and '_'");
          }
          const YAML::Node value = it->second;  // a copy: it-> yields a temporary proxy
          if (value.IsMap()) {
            walk(value, key);
            continue;
          }
          auto found = seen.find(key);
          if (found != seen.end()) {
            throw InputError(where + ": key '" + key + "' is defined twice (also at " +
                             source_name + ":" + std::to_string(found->second) + ")");
          }
          seen.emplace(key, line);
          out.push_back({key, flow_text(value, key, where), where + suffix});
        }
      };
  if (!map.IsDefined() || map.IsNull()) return out;
  if (!map.IsMap()) {
    throw InputError(source_name + ":" + std::to_string(line_of(map)) +
                     ": expected a mapping of keys to values");
  }
  walk(map, prefix);
  return out;
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// Free functions

const char* param_kind_name(ParamKind kind) {
  switch (kind) {
    case ParamKind::kNumber: return "a number";
    case ParamKind::kBool: return "true or false";
    case ParamKind::kString: return "a string";
    case ParamKind::kList: return "a list";
  }
  return "a value";
}

std::string project_data_dir() {
#ifdef BIPED_INSTALL_DATA_REL
  // An installed program (PREFIX/bin/biped) reads the copy installed beside it
  // (PREFIX/share/biped/data), never the source tree it was built from, which may be gone.
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = exe.parent_path() / BIPED_INSTALL_DATA_REL;
    if (std::filesystem::is_directory(installed / "params", ec)) {
      return installed.lexically_normal().string();
    }
  }
#endif
#ifdef BIPED_DATA_DIR
  return BIPED_DATA_DIR;
#else
  return "data";
#endif
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  std::string best;
  std::size_t best_d = limit + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

std::string format_double(double value) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), value);
  return std::string(buf, res.ptr);
}

SetArg parse_set_argument(const std::string& argument) {
  const std::size_t eq = argument.find('=');
  if (eq == std::string::npos) {
    throw InputError("--set '" + argument + "': expected key=value (e.g. --set walk.steps=4)");
  }
  const std::string key = trim(argument.substr(0, eq));
  const std::string value = trim(argument.substr(eq + 1));
  if (key.empty()) {
    throw InputError("--set '" + argument + "': empty key; expected key=value");
  }
  if (!detail::is_dotted_key(key)) {
    throw InputError("--set '" + argument + "': key '" + key +
                     "' is not a dotted name (letters, digits, '_' separated by '.')");
  }
  if (value.empty()) {
    throw InputError("--set '" + argument + "': empty value for key '" + key + "'");
  }
  return {key, value, "--set"};
}

std::vector<SetArg> parse_set_arguments(const std::vector<std::string>& arguments) {
  std::vector<SetArg> sets;
  sets.reserve(arguments.size());
  for (const std::string& a : arguments) sets.push_back(parse_set_argument(a));
  return sets;
}

// ---------------------------------------------------------------------------------------------
// ParamSet

ParamSet::Value ParamSet::parse_value(const std::string& key, const std::string& value_text,
                                      const std::string& source) {
  YAML::Node node;
  try {
    node = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": " + key + " = " + value_text + ": not a valid YAML value (" +
                     e.msg + ")");
  }
  if (!node.IsDefined() || node.IsNull()) {
    throw InputError(source + ": " + key + " = " + value_text + ": missing value");
  }
  Value v;
  v.source = source;
  v.text = detail::flow_text(node, key, source);
  if (node.IsScalar()) {
    v.kind = classify_scalar(node.Scalar(), is_quoted(node));
    v.scalar = node.Scalar();
  } else {
    v.kind = ParamKind::kList;
    for (const YAML::Node& item : node) {
      v.items.push_back(item.Scalar());
      v.item_kinds.push_back(classify_scalar(item.Scalar(), is_quoted(item)));
    }
  }
  return v;
}

void ParamSet::add(const std::string& key, const std::string& value_text,
                   const std::string& source) {
  if (!detail::is_dotted_key(key)) {
    throw InputError(source + ": '" + key +
                     "': a key is dotted names made of letters, digits and '_'");
  }
  auto found = values_.find(key);
  if (found != values_.end()) {
    throw InputError(source + ": key '" + key + "' is already defined at " +
                     found->second.source);
  }
  // A key may not be both a value and a section ("a" and "a.b").
  for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', dot + 1)) {
    auto parent = values_.find(key.substr(0, dot));
    if (parent != values_.end()) {
      throw InputError(source + ": key '" + key + "' nests under '" + parent->first +
                       "', which is a value (defined at " + parent->second.source + ")");
    }
  }
  auto child = values_.lower_bound(key + ".");
  if (child != values_.end() && child->first.compare(0, key.size() + 1, key + ".") == 0) {
    throw InputError(source + ": key '" + key + "' is also a section holding '" + child->first +
                     "' (defined at " + child->second.source + ")");
  }
  values_.emplace(key, parse_value(key, value_text, source));
}

namespace {

std::string describe_value_type(ParamKind kind, const std::vector<ParamKind>& item_kinds) {
  if (kind != ParamKind::kList) return param_kind_name(kind);
  const std::size_t n = item_kinds.size();
  if (n == 0) return "an empty list";
  bool same = true;
  for (ParamKind k : item_kinds) same = same && k == item_kinds[0];
  if (same) {
    return "a list of " + std::to_string(n) + " " +
           (n == 1 ? singular_kind(item_kinds[0]) : plural_kind(item_kinds[0]));
  }
  std::string s = "a list of " + std::to_string(n) + " items (";
  for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + singular_kind(item_kinds[i]);
  return s + ")";
}

}  // namespace

void ParamSet::remove(const std::string& key) {
  find(key);  // throws when absent
  values_.erase(key);
}

void ParamSet::rename(const std::string& from, const std::string& to, const std::string& note) {
  const Value v = find(from);
  values_.erase(from);
  add(to, v.text, v.source + " " + note);
}

void ParamSet::override(const std::string& key, const std::string& value_text,
                        const std::string& source) {
  auto found = values_.find(key);
  if (found == values_.end()) {
    std::vector<std::string> keys;
    keys.reserve(values_.size());
    for (const auto& kv : values_) keys.push_back(kv.first);
    std::string msg = source + ": unknown key '" + key + "'";
    const std::string guess = closest_match(key, keys);
    if (!guess.empty()) {
      msg += " (did you mean '" + guess + "'?)";
    } else {
      // List the known keys of the deepest known section, if any.
      std::string section = key;
      std::vector<std::string> under;
      while (under.empty()) {
        const std::size_t dot = section.rfind('.');
        if (dot == std::string::npos) break;
        section = section.substr(0, dot);
        for (const std::string& k : keys) {
          if (k.compare(0, section.size() + 1, section + ".") == 0) under.push_back(k);
        }
      }
      if (!under.empty()) {
        msg += " (keys under '" + section + "':";
        for (std::size_t i = 0; i < under.size() && i < 12; ++i) msg += " " + under[i];
        if (under.size() > 12) msg += " ...";
        msg += ")";
      }
    }
    throw InputError(msg);
  }
  Value v = parse_value(key, value_text, source);
  const Value& old = found->second;
  // `inherit` stands for a number (an optional number's "no value of its own"): an override may
  // switch between the two; whether the key takes `inherit` is its binder's business.
  const auto inherit = [](const Value& x) { return x.kind == ParamKind::kString && x.scalar == params::kInherit; };
  const bool number_or_inherit = (v.kind == ParamKind::kNumber && inherit(old)) || (inherit(v) && old.kind == ParamKind::kNumber);
  if (!number_or_inherit && (v.kind != old.kind || v.item_kinds != old.item_kinds)) {
    throw InputError(source + ": " + key + " = " + v.text + ": expected " +
                     describe_value_type(old.kind, old.item_kinds) + ", like the default " +
                     old.text + " (" + old.source + ")");
  }
  found->second = std::move(v);
}

void ParamSet::apply(const std::vector<ParamEntry>& overrides) {
  for (const ParamEntry& e : overrides) override(e.key, e.value_text, e.source);
}

const ParamSet::Value& ParamSet::find(const std::string& key) const {
  auto found = values_.find(key);
  if (found == values_.end()) {
    std::vector<std::string> keys;
    for (const auto& kv : values_) keys.push_back(kv.first);
    std::string msg = "parameter '" + key + "' is not defined by the parameter files";
    const std::string guess = closest_match(key, keys);
    if (!guess.empty()) msg += " (did you mean '" + guess + "'?)";
    throw InputError(msg);
  }
  used_.insert(key);
  return found->second;
}

const std::string& ParamSet::value_text(const std::string& key) const { return find(key).text; }
const std::string& ParamSet::source(const std::string& key) const { return find(key).source; }
ParamKind ParamSet::kind(const std::string& key) const { return find(key).kind; }

double ParamSet::get_double(const std::string& key, double min, double max) const {
  const Value& v = find(key);
  double x = 0.0;
  if (v.kind != ParamKind::kNumber || !to_double(v.scalar, &x) || x < min || x > max) {
    throw InputError(v.source + ": " + key + " = " + v.text + ": expected " +
                     describe_range("a number", min, max));
  }
  return x;
}

int ParamSet::get_int(const std::string& key, int min, int max) const {
  const Value& v = find(key);
  const auto fail = [&]() {
    std::string what = "an integer";
    if (min > std::numeric_limits<int>::min() && max < std::numeric_limits<int>::max()) {
      what += " in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
    } else if (min > std::numeric_limits<int>::min()) {
      what += " >= " + std::to_string(min);
    } else if (max < std::numeric_limits<int>::max()) {
      what += " <= " + std::to_string(max);
    }
    return InputError(v.source + ": " + key + " = " + v.text + ": expected " + what);
  };
  if (v.kind != ParamKind::kNumber || !is_integer_text(v.scalar)) throw fail();
  std::string s = v.scalar;
  if (s[0] == '+') s.erase(0, 1);
  long long x = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), x);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size() || x < min || x > max) throw fail();
  return static_cast<int>(x);
}

bool ParamSet::get_bool(const std::string& key) const {
  const Value& v = find(key);
  if (v.kind != ParamKind::kBool) {
    throw InputError(v.source + ": " + key + " = " + v.text + ": expected true or false");
  }
  return v.scalar[0] == 't' || v.scalar[0] == 'T';
}

std::string ParamSet::get_string(const std::string& key) const {
  const Value& v = find(key);
  if (v.kind != ParamKind::kString) {
    throw InputError(v.source + ": " + key + " = " + v.text + ": expected a string");
  }
  return v.scalar;
}

std::string ParamSet::get_enum(const std::string& key,
                               std::initializer_list<const char*> allowed) const {
  const Value& v = find(key);
  if (v.kind == ParamKind::kString) {
    for (const char* a : allowed) {
      if (v.scalar == a) return v.scalar;
    }
  }
  std::string list;
  for (const char* a : allowed) list += (list.empty() ? "" : " | ") + std::string(a);
  throw InputError(v.source + ": " + key + " = " + v.text + ": expected one of " + list);
}

std::vector<double> ParamSet::get_doubles(const std::string& key, std::size_t n, double min,
                                          double max) const {
  const Value& v = find(key);
  std::vector<double> out;
  bool ok = v.kind == ParamKind::kList && v.items.size() == n;
  for (std::size_t i = 0; ok && i < n; ++i) {
    double x = 0.0;
    ok = v.item_kinds[i] == ParamKind::kNumber && to_double(v.items[i], &x) && x >= min &&
         x <= max;
    out.push_back(x);
  }
  if (!ok) {
    throw InputError(v.source + ": " + key + " = " + v.text + ": expected a list of " +
                     std::to_string(n) + " " + describe_range("numbers", min, max));
  }
  return out;
}

std::vector<std::string> ParamSet::unused_keys() const {
  std::vector<std::string> out;
  for (const auto& kv : values_) {
    if (used_.count(kv.first) == 0) out.push_back(kv.first);
  }
  return out;
}

std::vector<ParamEntry> ParamSet::entries() const {
  std::vector<ParamEntry> out;
  out.reserve(values_.size());
  for (const auto& kv : values_) out.push_back({kv.first, kv.second.text, kv.second.source});
  return out;
}

std::string ParamSet::to_yaml() const {
  std::string out;
  for (const auto& kv : values_) {
    out += kv.first + ": " + kv.second.text + "  # " + kv.second.source + "\n";
  }
  return out;
}

bool ParamSet::operator==(const ParamSet& other) const {
  if (values_.size() != other.values_.size()) return false;
  auto a = values_.begin();
  auto b = other.values_.begin();
  for (; a != values_.end(); ++a, ++b) {
    if (a->first != b->first || a->second.text != b->second.text ||
        a->second.source != b->second.source) {
      return false;
    }
  }
  return true;
}

ParamSet from_entries(const std::vector<ParamEntry>& entries) {
  ParamSet set;
  for (const ParamEntry& e : entries) set.add(e.key, e.value_text, e.source);
  return set;
}

ParamSet parse_param_text(const std::string& yaml_text, const std::string& source_name) {
  const YAML::Node root = detail::parse_yaml(yaml_text, source_name);
  ParamSet set;
  for (const ParamEntry& e : detail::flatten(root, "", source_name, "")) {
    set.add(e.key, e.value_text, e.source);
  }
  return set;
}

ParamSet load_param_files(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError(dir + ": parameter folder not found");
  }
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 5 && name.compare(name.size() - 5, 5, ".yaml") == 0 &&
        e.is_regular_file(ec)) {
      names.push_back(name);
    }
  }
  if (ec) throw InputError(dir + ": cannot list the parameter folder: " + ec.message());
  std::sort(names.begin(), names.end());
  if (names.empty()) throw InputError(dir + ": no *.yaml parameter files in the folder");
  ParamSet set;
  for (const std::string& name : names) {
    const std::string path = (fs::path(dir) / name).string();
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot read the parameter file");
    std::ostringstream text;
    text << in.rdbuf();
    const YAML::Node root = detail::parse_yaml(text.str(), path);
    for (const ParamEntry& e : detail::flatten(root, "", path, "")) {
      set.add(e.key, e.value_text, e.source);
    }
  }
  return set;
}

}  // namespace biped::app
