#include "app/param_migrations.h"

#include "app/params.h"
#include "base/input_error.h"

namespace biped::app {

const std::vector<ParamMigration>& param_migrations() {
  static const std::vector<ParamMigration> steps = {
      {0,
       "logs written before parameter schema versions: the controller keys added with a default that changed "
       "what the controller did get the value of before them; a 0 that meant another key's value is "
       "`inherit`",
       {
           {"controller.reactive.release_capture_gain", "0"},
           {"controller.stabilizer.ground_follow_gain_1_s", "0"},
           {"controller.stabilizer.ground_follow_dead_band_rad", "0"},
           {"controller.stabilizer.ground_follow_lead", "0"},
           {"controller.reactive.landing_edge_reference_at_sole_only", "false"},
           {"controller.reactive.landing_settle_in_landing_phase", "false"},
           {"controller.reactive.off_plan_damping_nms_rad", "inherit"},
           {"controller.reactive.retreat_at_release_deadline", "false"},
           {"controller.reactive.landing_height_from_feet", "false"},
           {"controller.reactive.off_plan_tilt_rad", "0"},
           {"controller.reactive.rise_to_stance_height", "false"},
           {"controller.reactive.rise_wait_max_extension", "1"},
           {"controller.ik_clamp_to_limits", "false"},
           {"controller.reactive.off_plan_force_difference_damping_ns_m", "inherit"},
           {"controller.reactive.off_plan_ground_follow_cop_fraction", "inherit"},
           {"controller.zmp_inward_offset_m", "0"},
           {"controller.reactive.off_plan_lead_at_rim", "false"},
           // Added off (011094f) and turned on later (8797fda): before it, the pattern heard of a
           // collision only at its release or the landing.
           {"controller.reactive.replan_on_contact", "false"},
       },
       {
           {"controller.reactive.off_plan_damping_nms_rad", 0.0, "inherit",
            "the stabilizer's damping_nms_rad"},
           {"controller.reactive.off_plan_force_difference_damping_ns_m", 0.0, "inherit",
            "the stabilizer's force_difference_damping_ns_m"},
           {"controller.reactive.off_plan_ground_follow_cop_fraction", 0.0, "inherit",
            "the stabilizer's ground_follow_cop_fraction"},
           {"controller.reactive.tilted_damping_nms_rad", 0.0, "inherit", "off_plan_damping_nms_rad"},
       },
       {},
       {}},
      {1,
       "the additions beyond the paper left controller.reactive and controller.stabilizer for groups of their "
       "own (release, clearance, landing, off_plan, ground_follow), each with its switch, and "
       "controller.additions selects them; the values are the same",
       {},
       {},
       {
           {"controller.reactive.release_min_time_to_landing_s", "controller.release.min_time_to_landing_s"},
           {"controller.reactive.retreat_at_release_deadline", "controller.release.retreat_at_deadline"},
           {"controller.reactive.retreat_m", "controller.release.retreat_m"},
           {"controller.reactive.release_delay_max_s", "controller.release.delay_max_s"},
           {"controller.reactive.release_capture_gain", "controller.release.capture_gain"},
           {"controller.reactive.release_capture_max_m", "controller.release.capture_max_m"},
           {"controller.reactive.landing_height_from_feet", "controller.clearance.landing_height_from_feet"},
           {"controller.reactive.rise_to_stance_height", "controller.clearance.rise_to_stance_height"},
           {"controller.reactive.rise_to_stance_margin_m", "controller.clearance.rise_to_stance_margin_m"},
           {"controller.reactive.rise_wait_max_extension", "controller.clearance.rise_wait_max_extension"},
           {"controller.reactive.obstacle_clearance_m", "controller.clearance.obstacle_clearance_m"},
           {"controller.reactive.landing_compliance_s", "controller.landing.compliance_s"},
           {"controller.reactive.landing_flat_fraction", "controller.landing.flat_fraction"},
           {"controller.reactive.landing_edge_damping_nms_rad", "controller.landing.edge_damping_nms_rad"},
           {"controller.reactive.landing_edge_rate_limit_rad_s", "controller.landing.edge_rate_limit_rad_s"},
           {"controller.reactive.landing_hold_angle", "controller.landing.hold_angle"},
           {"controller.reactive.landing_edge_pivot", "controller.landing.edge_pivot"},
           {"controller.reactive.landing_edge_reference_at_sole_only", "controller.landing.edge_reference_at_sole_only"},
           {"controller.reactive.landing_settle_in_landing_phase", "controller.landing.settle_in_landing_phase"},
           {"controller.reactive.landing_settle_speed_m_s", "controller.landing.settle_speed_m_s"},
           {"controller.reactive.landing_settle_force_n", "controller.landing.settle_force_n"},
           {"controller.reactive.landing_settle_delay_s", "controller.landing.settle_delay_s"},
           {"controller.reactive.off_plan_damping_nms_rad", "controller.off_plan.damping_nms_rad"},
           {"controller.reactive.off_plan_force_difference_damping_ns_m", "controller.off_plan.force_difference_damping_ns_m"},
           {"controller.reactive.off_plan_ground_follow_cop_fraction", "controller.off_plan.ground_follow_cop_fraction"},
           {"controller.reactive.off_plan_lead_at_rim", "controller.off_plan.lead_at_rim"},
           {"controller.reactive.off_plan_tilt_rad", "controller.off_plan.tilt_rad"},
           {"controller.reactive.off_plan_tilt_window_s", "controller.off_plan.tilt_window_s"},
           {"controller.reactive.tilted_damping_nms_rad", "controller.off_plan.tilted_damping_nms_rad"},
           {"controller.stabilizer.ground_follow_gain_1_s", "controller.ground_follow.gain_1_s"},
           {"controller.stabilizer.ground_follow_dead_band_rad", "controller.ground_follow.dead_band_rad"},
           {"controller.stabilizer.ground_follow_lead", "controller.ground_follow.lead"},
           {"controller.stabilizer.ground_follow_min_load", "controller.ground_follow.min_load"},
           {"controller.stabilizer.ground_follow_cop_fraction", "controller.ground_follow.cop_fraction"}
       },
       {}},
      {2,
       "the waist attitude left the sensor frame (it is only in /truth): the controller always estimates it "
       "with its filter from the gyro and accelerometer, and controller.attitude.ideal is gone",
       {},
       {},
       {},
       {
           {"controller.attitude.ideal", "false",
            "the controller runs its attitude filter on the logged gyro and accelerometer (the log's sensor "
            "frames carry the simulator's attitude, which this build does not read)"},
       }},
      {3,
       "two additions beyond the paper that changed no walk in the paired sweeps were removed (issue 29, item 4: "
       "docs/experiments.md): the rise-wait limit and the clamped leg IK",
       {},
       {},
       {},
       {
           {"controller.clearance.rise_wait_max_extension", "1",
            "a lower foot waits to rise to the stance height however stretched its leg"},
           {"controller.ik_clamp_to_limits", "false",
            "the leg IK is not clamped to the joint limits"},
       }},
      {4,
       "the lead at the rim off the plan was removed (not confirmed on fresh cases: "
       "data/suites/lead_at_rim_confirm.yaml); version 6 brought it back, so a version-4 log keeps its value",
       {},
       {},
       {},
       {}},
      {5,
       "the lead at the rim off the plan came back, confirmed by a larger run decided before it was walked "
       "(issue 29, item 4: data/suites/lead_at_rim_decide.yaml, docs/experiments.md); version-5 builds walked without it",
       {
           {"controller.off_plan.lead_at_rim", "false"},
       },
       {},
       {},
       {}},
      {6,
       "controller.clearance.slid_off_m: a foot that slid off what it touched down on rises clear of it before "
       "moving forward (on by default at its first commit, off since: docs/experiments.md); older builds had none",
       {
           {"controller.clearance.slid_off_m", "0"},
       },
       {},
       {},
       {}},
      {7,
       "controller.clearance.slid_off_m was removed (no threshold of it helped the phase map without costing the "
       "fields: docs/experiments.md); controller.reactive.sensor_foot_mass_kg came, older builds used the URDF's "
       "sole link",
       {
           {"controller.reactive.sensor_foot_mass_kg", "0"},
       },
       {},
       {},
       {
           {"controller.clearance.slid_off_m", "0",
            "a foot lifting off below where it touched down rises as any other (the slid-off rise is gone)"},
       }},
      {8,
       "controller.release.retreat_on_held_contact: a vertical contact while a held foot is above where it was "
       "stopped retreats instead of landing (confirmed on fresh cases: data/suites/held_contact_retreat_confirm.yaml); "
       "older builds landed there",
       {
           {"controller.release.retreat_on_held_contact", "false"},
       },
       {},
       {},
       {}},
  };
  return steps;
}

namespace {
// The name `key` of an older schema has in this build's (after every later rename).
std::string current_name(std::string key) {
  for (const ParamMigration& step : param_migrations()) {
    for (const KeyRenamed& r : step.renamed) {
      if (r.from == key) key = r.to;
    }
  }
  return key;
}

// The value this build behaves as for a key (named as now) a version removed; "" for a key no
// version removed.
std::string removed_as(const std::string& key) {
  for (const ParamMigration& step : param_migrations()) {
    for (const KeyRemoved& r : step.removed) {
      if (r.key == key) return r.same_as;
    }
  }
  return "";
}
}  // namespace

std::vector<std::string> migrate_params(ParamSet& params, int version, const std::string& log_path) {
  if (version < 0 || version > kParamSchemaVersion) {
    throw InputError(log_path + ": parameter schema version " + std::to_string(version) +
                     (version < 0
                          ? " is not a version"
                          : " is newer than this build's (" + std::to_string(kParamSchemaVersion) +
                                "): this build does not know what its parameters mean; read it with a build "
                                "of that version or later"));
  }
  std::vector<std::string> notes;
  const std::string from_log = "not in " + log_path;
  for (const ParamMigration& step : param_migrations()) {
    if (step.from < version) continue;
    const std::string to = std::to_string(step.from + 1);
    for (const KeyRenamed& r : step.renamed) {
      if (!params.has(r.from) || params.has(r.to)) continue;
      params.rename(r.from, r.to, "(parameter schema version " + to + ": was " + r.from + ")");  // same value: no note
    }
    for (const ValueRewritten& r : step.rewritten) {
      if (!params.has(r.key) || params.kind(r.key) != ParamKind::kNumber) continue;
      const std::string old_text = params.value_text(r.key);
      if (params.get_double(r.key) != r.old_number) continue;
      params.override(r.key, r.new_value,
                      params.source(r.key) + ", " + old_text + " read as " + r.new_value +
                          " (parameter schema version " + to + ")");
      notes.push_back(log_path + ": parameter " + r.key + " = " + old_text + " meant " + r.meant +
                      " before parameter schema version " + to + ": read as " + r.new_value);
    }
    for (const KeyAdded& a : step.added) {
      if (params.has(a.key)) continue;
      params.add(a.key, a.value,
                 "the value before " + a.key + " existed (parameter schema version " + to + "), " + from_log);
      // A key a later version removed, with the value this build behaves as: nothing to note.
      if (removed_as(current_name(a.key)) == a.value) continue;
      std::string now = "?";
      for (const params::Description& d : declared_params()) {
        if (d.key == current_name(a.key)) now = d.value_text;
      }
      notes.push_back(log_path + ": parameter " + a.key +
                      " is not in the log (an older build wrote it): " + a.value +
                      ", the behaviour before it existed, is used (the current default is " + now + ")");
    }
    for (const KeyRemoved& r : step.removed) {
      if (!params.has(r.key)) continue;
      const std::string old_text = params.value_text(r.key);
      params.remove(r.key);
      if (old_text == r.same_as) continue;
      notes.push_back(log_path + ": parameter " + r.key + " = " + old_text +
                      " was removed in parameter schema version " + to + ": " + r.now);
    }
  }
  const std::string controller_prefix = std::string(controller::ControllerParams::kKeyPrefix) + ".";
  for (const params::Description& d : declared_params()) {
    if (d.group || d.key.compare(0, controller_prefix.size(), controller_prefix) != 0 || params.has(d.key))
      continue;
    params.add(d.key, d.value_text, "the declared default, " + from_log);
    notes.push_back(log_path + ": parameter " + d.key +
                    " is not in the log (an older build wrote it): the current default " + d.value_text +
                    " is used");
  }
  return notes;
}

}  // namespace biped::app
