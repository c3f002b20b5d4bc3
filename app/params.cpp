#include "app/params.h"

#include <optional>
#include <utility>

#include "base/input_error.h"

namespace biped::app {
namespace {

using params::Description;
using params::FieldInfo;
using params::Kind;

// Fills a struct's declared fields from a ParamSet, each read as its declaration says: the kind
// of value, the range, `inherit` for an optional number. Every message is the getters' "SOURCE:
// KEY = VALUE: expected ..." with the declaration's allowed values.
class Binder {
 public:
  explicit Binder(const ParamSet& p) : p_(p) {}

  void operator()(const FieldInfo& i, double& x) const { x = number(i, Kind::kNumber); }
  void operator()(const FieldInfo& i, int& x) const {
    (void)p_.value_text(i.key);  // a missing key: the getters' "not defined" message
    try {
      x = p_.get_int(i.key);
    } catch (const InputError&) {
      bad(i, Kind::kInteger);
    }
    if (!i.range.contains(static_cast<double>(x))) bad(i, Kind::kInteger);
  }
  void operator()(const FieldInfo& i, bool& x) const { x = p_.get_bool(i.key); }
  void operator()(const FieldInfo& i, std::string& x) const {
    (void)p_.value_text(i.key);
    if (p_.kind(i.key) == ParamKind::kString) {
      x = p_.get_string(i.key);
      for (const std::string& w : i.choices) {
        if (w == x) return;
      }
    }
    bad(i, Kind::kWord);
  }
  void operator()(const FieldInfo& i, std::optional<double>& x) const {
    (void)p_.value_text(i.key);
    if (p_.kind(i.key) == ParamKind::kString && p_.get_string(i.key) == params::kInherit) {
      x.reset();
      return;
    }
    x = number(i, Kind::kOptionalNumber);
  }

 private:
  [[noreturn]] void bad(const FieldInfo& i, Kind kind) const {
    throw InputError(p_.source(i.key) + ": " + i.key + " = " + p_.value_text(i.key) + ": expected " +
                     params::allowed_text(i, kind));
  }
  double number(const FieldInfo& i, Kind kind) const {
    (void)p_.value_text(i.key);
    double x = 0.0;
    try {
      x = p_.get_double(i.key);
    } catch (const InputError&) {
      bad(i, kind);
    }
    if (!i.range.contains(x)) bad(i, kind);
    return x;
  }

  const ParamSet& p_;
};

std::string last_name(const std::string& key) { return key.substr(key.rfind('.') + 1); }

}  // namespace

std::string short_allowed(const Description& d) {
  std::string s = d.allowed;
  for (const char* prefix : {"a number in ", "a number "}) {
    const std::string p = prefix;
    if (s.compare(0, p.size(), p) == 0) return s.substr(p.size());
  }
  if (s.compare(0, 3, "an ") == 0) return s.substr(3);
  return s;
}

sim::SimParams bind_sim_params(const ParamSet& p) {
  sim::SimParams s;
  Binder b(p);
  params::visit(s, sim::SimParams::kKeyPrefix, b);
  s.validate();
  return s;
}

controller::ControllerParams bind_controller_params(const ParamSet& p) {
  controller::ControllerParams c;
  Binder b(p);
  params::visit(c, controller::ControllerParams::kKeyPrefix, b);
  c.pattern.com_height_m = c.com_height_m;
  c.validate();
  return c;
}

controller::WalkPlanParams walk_plan(const Scenario& s) {
  controller::WalkPlanParams w;
  if (!s.walk) return w;
  w.enabled = true;
  w.start_s = s.walk->start_s;
  w.steps = s.walk->steps;
  w.step_lengths_m = s.walk->step_lengths_m;
  w.step_width_m = s.walk->step_width_m;
  w.single_support_s = s.walk->single_support_s;
  w.double_support_s = s.walk->double_support_s;
  w.first_swing_foot = s.walk->first_swing_foot;
  w.validate();
  return w;
}

sim::SimSetup sim_setup(const Scenario& s, const sim::SimParams& params) {
  sim::SimSetup setup;
  setup.params = params;
  setup.upper_body = s.robot.upper_body == UpperBody::kFull ? sim::UpperBody::kFull : sim::UpperBody::kLocked;
  setup.seed = s.seed;
  setup.initial_q_rad = half_sitting_posture();
  setup.terrain = s.terrain.tiles;
  return setup;
}

ParamSet load_params_for(const Scenario& s) {
  ParamSet p = load_param_files(project_data_dir() + "/params");
  p.apply(s.params);
  return p;
}

void check_all_used(const ParamSet& p) {
  const auto unused = p.unused_keys();
  if (!unused.empty()) {
    throw InputError(p.source(unused.front()) + ": " + unused.front() + ": a parameter no part of biped reads");
  }
}

const std::vector<std::string>& param_sections() {
  static const std::vector<std::string> sections = {controller::ControllerParams::kKeyPrefix,
                                                    sim::SimParams::kKeyPrefix};
  return sections;
}

const std::vector<Description>& declared_params() {
  static const std::vector<Description> all = [] {
    std::vector<Description> d = params::describe(controller::ControllerParams{}, controller::ControllerParams::kKeyPrefix);
    const std::vector<Description> s = params::describe(sim::SimParams{}, sim::SimParams::kKeyPrefix);
    d.insert(d.end(), s.begin(), s.end());
    return d;
  }();
  return all;
}

std::string param_file_yaml(const std::string& section) {
  const char* what = nullptr;
  const char* where = nullptr;
  if (section == controller::ControllerParams::kKeyPrefix) {
    what = "Walking controller parameters";
    where = "controller/walking_params.h and the controller headers it includes";
  } else if (section == sim::SimParams::kKeyPrefix) {
    what = "Simulator parameters";
    where = "sim/sim_params.h";
  } else {
    std::string list;
    for (const std::string& s : param_sections()) list += (list.empty() ? "" : ", ") + s;
    throw InputError("parameter file section '" + section + "': expected one of " + list);
  }
  std::string out;
  out += "# " + std::string(what) + ", with their defaults. GENERATED from the declarations (the visit of\n";
  out += "# each parameter struct, " + std::string(where) + ") by\n";
  out += "#   biped params --yaml " + section + " > data/params/" + section + ".yaml\n";
  out += "# Edit the declarations and regenerate; tests/app/params_test.cpp checks that this file is\n";
  out += "# what they give. Each key's comment: what it does (unit, allowed values). `biped params KEY`\n";
  out += "# prints the same; docs/controller.md says how the parts work.\n";
  out += section + ":\n";
  const std::string prefix = section + ".";
  for (const Description& d : declared_params()) {
    if (d.key.compare(0, prefix.size(), prefix) != 0) continue;
    std::size_t depth = 0;
    for (char c : d.key) depth += c == '.' ? 1 : 0;
    const std::string indent(2 * depth, ' ');
    if (d.group) {
      out += indent + last_name(d.key) + ":  # " + d.doc + "\n";
      continue;
    }
    out += indent + "# " + d.doc;
    if (d.kind != Kind::kBool) {
      out += "  (" + (d.unit.empty() ? std::string() : d.unit + ", ") + short_allowed(d) + ")";
    }
    out += "\n" + indent + last_name(d.key) + ": " + d.value_text + "\n";
  }
  return out;
}

}  // namespace biped::app
