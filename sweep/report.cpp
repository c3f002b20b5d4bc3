#include "sweep/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "plot/sweep_figures.h"
#include "base/input_error.h"
#include "sweep/runner.h"
#include "sweep/stats.h"

namespace biped::sweep {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

bool walked(const json& r) { return r.value("outcome", "") == "walked"; }
bool ran(const json& r) { return r.value("outcome", "") != "error"; }

std::string pct_interval(const RateInterval& ri) {
  return fmt("%.1f", 100 * ri.rate) + " % (" + fmt("%.1f", 100 * ri.low) + "-" + fmt("%.1f", 100 * ri.high) + " %)";
}

std::vector<std::string> variants_in_order(const std::vector<json>& rs) {
  std::vector<std::string> v;
  for (const json& r : rs) {
    const std::string name = r.value("variant", "");
    if (std::find(v.begin(), v.end(), name) == v.end()) v.push_back(name);
  }
  return v;
}

struct Counts {
  int walked = 0, fell = 0, timeout = 0, error = 0;
  int ran() const { return walked + fell + timeout; }
};

void count(Counts& c, const json& r) {
  const std::string o = r.value("outcome", "");
  if (o == "walked") ++c.walked;
  else if (o == "fell") ++c.fell;
  else if (o == "timeout") ++c.timeout;
  else ++c.error;
}

std::string counts_row(const Counts& c) {
  const RateInterval ri = wilson_interval(c.walked, c.ran());
  return std::to_string(c.walked) + " / " + std::to_string(c.ran()) + " | " + std::to_string(c.fell) + " | " +
         std::to_string(c.timeout) + " | " + std::to_string(c.error) + " | " + (c.ran() ? pct_interval(ri) : "-");
}

// Paired table: for each case group both settings ran, walked by both / only A / only B / neither.
struct Paired {
  int both = 0, only_a = 0, only_b = 0, neither = 0;
};

// Walked (true) or not per case group and variant.
using ByGroup = std::map<std::string, std::map<std::string, bool>>;

// Variant a against b on the groups both ran (and that `keep` accepts).
template <class Keep>
Paired pair_up(const ByGroup& by_group, const std::string& a, const std::string& b, Keep keep) {
  Paired p;
  for (const auto& [g, m] : by_group) {
    if (!keep(g)) continue;
    const auto x = m.find(a), y = m.find(b);
    if (x == m.end() || y == m.end()) continue;
    if (x->second && y->second) ++p.both;
    else if (x->second) ++p.only_a;
    else if (y->second) ++p.only_b;
    else ++p.neither;
  }
  return p;
}

std::string paired_row(const Paired& p) {
  return std::to_string(p.both) + " | " + std::to_string(p.only_a) + " | " + std::to_string(p.only_b) + " | " +
         std::to_string(p.neither) + " | " + fmt("%.3g", mcnemar_exact_p(p.only_a, p.only_b));
}

std::string phase_key(const json& r) {
  const json& p = r["phase_map"];
  return r.value("entry", "") + " | " + p.value("foot", "") + " | " + r.value("variant", "") + " | " +
         (p.value("noise", false) ? "with sensor noise" : "noise-free");
}

// What the swing did at the block: released (got over it), held (stopped short), or met no
// horizontal contact (came down on it, or passed over it).
char collision_letter(const json& r) {
  if (!r.contains("collision") || r["collision"].is_null()) return 'n';
  return r["collision"].value("released", false) ? 'r' : 'h';
}

std::string phase_map_section(const std::vector<json>& rs) {
  std::map<std::string, std::vector<const json*>> panels;
  std::vector<std::string> order;
  for (const json& r : rs) {
    if (!r.contains("phase_map") || !ran(r)) continue;
    const std::string k = phase_key(r);
    if (!panels.count(k)) order.push_back(k);
    panels[k].push_back(&r);
  }
  if (panels.empty()) return "";
  std::string s = "## Collision phase map\n\nWalked / cases per block height (rows) and phase of single support at which "
                  "the swing's toe reaches the block (columns); after it, what the swings did at the block: "
                  "r released (got over it), h held (stopped short), n no horizontal contact (came down on it or "
                  "passed over it).\n\n";
  for (const std::string& k : order) {
    std::set<double> hs, ps;
    std::map<std::pair<double, double>, std::array<int, 5>> cell;  // walked, total, r, h, n
    for (const json* r : panels[k]) {
      const double h = (*r)["phase_map"]["block_height_m"].get<double>();
      const double p = (*r)["phase_map"]["phase"].get<double>();
      hs.insert(h);
      ps.insert(p);
      auto& c = cell[{h, p}];
      c[0] += walked(*r);
      c[1] += 1;
      const char l = collision_letter(*r);
      c[l == 'r' ? 2 : l == 'h' ? 3 : 4] += 1;
    }
    s += "**" + k + "**\n\n| block height (cm) |";
    for (double p : ps) s += " " + fmt("%.2g", p) + " |";
    s += "\n|---|";
    for (std::size_t i = 0; i < ps.size(); ++i) s += "---|";
    s += "\n";
    for (double h : hs) {
      s += "| " + fmt("%.1f", 100 * h) + " |";
      for (double p : ps) {
        const auto it = cell.find({h, p});
        if (it == cell.end()) {
          s += " - |";
          continue;
        }
        const auto& c = it->second;
        std::string what;
        if (c[2]) what += "r" + std::to_string(c[2]);
        if (c[3]) what += std::string(what.empty() ? "" : " ") + "h" + std::to_string(c[3]);
        if (c[4]) what += std::string(what.empty() ? "" : " ") + "n" + std::to_string(c[4]);
        s += " " + std::to_string(c[0]) + "/" + std::to_string(c[1]) + " " + what + " |";
      }
      s += "\n";
    }
    s += "\n";
  }
  return s;
}

std::string scenario_name(const json& r) {
  // group = ENTRY/STEM[/noiseN]
  const std::string g = r.value("group", "");
  const std::size_t a = g.find('/');
  const std::string rest = a == std::string::npos ? g : g.substr(a + 1);
  const std::size_t b = rest.find('/');
  return b == std::string::npos ? rest : rest.substr(0, b);
}

std::string scenarios_section(const std::vector<json>& rs) {
  std::string clean, noisy;
  std::vector<std::pair<std::string, std::string>> keys;  // (scenario, variant) in order
  std::map<std::pair<std::string, std::string>, std::pair<int, std::vector<std::string>>> noise;
  for (const json& r : rs) {
    if (r.value("generator", "") != "scenarios") continue;
    if (r.value("seed", -1) < 0) {
      std::string row = "| " + scenario_name(r) + " | " + r.value("variant", "") + " | ";
      if (!ran(r)) {
        clean += row + "error: " + r.value("message", "") + " | | | | | | | |\n";
        continue;
      }
      const json& c = r["collision"];
      if (c.is_null()) {
        row += "- | - | - | ";
      } else {
        row += fmt("%.3f", c["t_s"].get<double>()) + " (" + c.value("foot", "") + ") | " + (c.value("released", false) ? "yes" : "no") +
               " | " + (c["landing_error_m"].is_null() ? "-" : fmt("%.3f", c["landing_error_m"].get<double>())) + " | ";
      }
      const json& off = r.contains("first_off_plan_landing") ? r["first_off_plan_landing"] : json(nullptr);
      row += (off.is_null() ? std::string("-") : off.value("kind", "") + " at " + fmt("%.3f", off["t_s"].get<double>()) + " s") + " | " +
             std::to_string(r.value("early_landings", 0)) + " / " + std::to_string(r.value("late_landings", 0)) + " | " +
             fmt("%.1f", r.value("swing_horizontal_impulse_ns", 0.0)) + " | " + fmt("%.1f", r.value("max_tilt_deg", 0.0)) + " | " +
             (r.value("outcome", "") == "fell" ? "fell (" + fmt("%.2f", r["fall_time_s"].get<double>()) + " s)" : r.value("outcome", "")) +
             " |\n";
      clean += row;
    } else {
      const auto k = std::make_pair(scenario_name(r), r.value("variant", ""));
      if (!noise.count(k)) keys.push_back(k);
      auto& n = noise[k];
      if (walked(r)) ++n.first;
      else n.second.push_back(std::to_string(r.value("seed", -1)) + " (" + r.value("outcome", "") + ")");
    }
  }
  std::string s;
  if (!clean.empty()) {
    s += "## Scenarios\n\nThe first horizontal collision (time, foot), whether it was released before the landing, the "
         "distance of that landing from the target planned at lift-off, the first landing off the planned time "
         "(early or late) and how many there were, the swing feet's "
         "horizontal impulse against what they hit (N s), the largest waist tilt and the outcome.\n\n"
         "| scenario | variant | first horizontal contact (s) | released | landing error (m) | first off-plan landing | "
         "early / late landings | impulse (N s) | max tilt (deg) | outcome |\n|---|---|---|---|---|---|---|---|---|---|\n" +
         clean + "\n";
  }
  if (!keys.empty()) {
    s += "## Scenarios with sensor noise\n\n| scenario | variant | walked | not walked at seeds |\n|---|---|---|---|\n";
    for (const auto& k : keys) {
      const auto& n = noise[k];
      const int total = n.first + static_cast<int>(n.second.size());
      std::string falls;
      for (const std::string& x : n.second) falls += (falls.empty() ? "" : ", ") + x;
      s += "| " + k.first + " | " + k.second + " | " + std::to_string(n.first) + " / " + std::to_string(total) + " | " +
           (falls.empty() ? "-" : falls) + " |\n";
    }
    s += "\n";
  }
  return s;
}

}  // namespace

ReportInput read_report_input(const std::string& dir) {
  ReportInput in;
  in.dir = dir;
  const std::string m = dir + "/sweep.json";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir + ": no such results folder");
  if (!fs::exists(m, ec)) throw InputError(m + ": missing; not a results folder of `biped sweep`");
  std::ifstream f(m);
  std::stringstream ss;
  ss << f.rdbuf();
  try {
    in.manifest = json::parse(ss.str());
  } catch (const std::exception& e) {
    throw InputError(m + ": not a sweep results manifest (" + e.what() + ")");
  }
  if (!in.manifest.is_object() || in.manifest.value("kind", "") != "biped sweep results") {
    throw InputError(m + ": not a sweep results manifest");
  }
  in.results = read_results(dir);
  if (in.results.empty()) throw InputError(dir + "/results.jsonl: no results yet");
  return in;
}

std::string fall_class(const json& r) {
  if (!r.contains("fall") || r["fall"].is_null()) return "";
  const json& f = r["fall"];
  const std::string d = f.value("direction", "");
  const std::string start = f.contains("start_phase") && f["start_phase"].is_string() ? f["start_phase"].get<std::string>() : "?";
  if (d == "forward" || d == "backward") return d;
  if (start.rfind("single support", 0) == 0) {
    const std::string swing = start.find("right swings") != std::string::npos ? "right" : "left";
    return std::string("sideways in single support, ") +
           (d == swing ? "toward the swinging foot" : "over the stance foot's outer edge");
  }
  return "sideways, started in " + start;
}

std::string report_markdown(const ReportInput& a, const ReportInput* b, const std::vector<std::string>& figures) {
  const std::vector<json>& rs = a.results;
  const std::vector<std::string> variants = variants_in_order(rs);
  std::string s = "# Sweep " + a.manifest.value("suite", std::string("?")) + "\n\n";
  const std::size_t expected = a.manifest.value("cases", std::size_t{0});
  s += "Results folder `" + a.dir + "`: " + std::to_string(rs.size()) + " of " + std::to_string(expected) + " cases (suite " +
       a.manifest.value("suite_path", std::string("?")) + ", fingerprint " + a.manifest.value("fingerprint", std::string("?")) +
       ", build " + a.manifest.value("build", std::string("?")) + ").";
  if (rs.size() < expected) s += " **Incomplete**: the rates are over the cases that have results.";
  s += "\n\n";

  // Rates per variant, and per seed set.
  std::set<std::string> seed_sets;
  for (const json& r : rs) seed_sets.insert(r.value("seed_set", ""));
  s += "## Walked rate per variant\n\nWalked: the plan completed without a fall; the rate is over the cases that ran "
       "(errors apart), with its 95 % Wilson interval.\n\n";
  s += "| variant | seeds | walked | fell | time ran out | error | rate (95 % interval) |\n|---|---|---|---|---|---|---|\n";
  for (const std::string& v : variants) {
    Counts all;
    std::map<std::string, Counts> per;
    for (const json& r : rs) {
      if (r.value("variant", "") != v) continue;
      count(all, r);
      count(per[r.value("seed_set", "")], r);
    }
    s += "| " + v + " | all | " + counts_row(all) + " |\n";
    if (per.size() > 1 || (per.size() == 1 && !per.begin()->first.empty())) {
      for (const auto& [set, c] : per) s += "| " + v + " | " + (set.empty() ? "as written" : set) + " | " + counts_row(c) + " |\n";
    }
  }
  s += "\n";

  // Each variant against the first on the same case groups.
  if (variants.size() > 1) {
    ByGroup by_group;
    for (const json& r : rs) {
      if (ran(r)) by_group[r.value("group", "")][r.value("variant", "")] = walked(r);
    }
    s += "## Paired against " + variants[0] + "\n\nOn the cases both ran (same terrain and seed): walked by both, by " +
         variants[0] + " only, by the variant only, by neither; two-sided exact McNemar p-value.\n\n";
    s += "| variant | both | " + variants[0] + " only | variant only | neither | McNemar p |\n|---|---|---|---|---|---|\n";
    for (std::size_t i = 1; i < variants.size(); ++i) {
      const Paired p = pair_up(by_group, variants[0], variants[i], [](const std::string&) { return true; });
      s += "| " + variants[i] + " | " + paired_row(p) + " |\n";
    }
    s += "\n";
    // The same per generator entry (ablations differ by terrain).
    std::map<std::string, std::string> entry_of;
    std::vector<std::string> entry_order;
    for (const json& r : rs) {
      const std::string e = r.value("entry", "");
      if (!entry_of.count(r.value("group", ""))) entry_of[r.value("group", "")] = e;
      if (std::find(entry_order.begin(), entry_order.end(), e) == entry_order.end()) entry_order.push_back(e);
    }
    if (entry_order.size() > 1) {
      s += "Per generator entry:\n\n| entry | variant | both | " + variants[0] + " only | variant only | neither | McNemar p |\n"
           "|---|---|---|---|---|---|---|\n";
      for (const std::string& e : entry_order) {
        for (std::size_t i = 1; i < variants.size(); ++i) {
          const Paired p = pair_up(by_group, variants[0], variants[i], [&](const std::string& g) { return entry_of[g] == e; });
          if (p.both + p.only_a + p.only_b + p.neither > 0) s += "| " + e + " | " + variants[i] + " | " + paired_row(p) + " |\n";
        }
      }
      s += "\n";
    }
  }

  // Per generator entry.
  std::vector<std::string> entries;
  for (const json& r : rs) {
    const std::string e = r.value("entry", "");
    if (std::find(entries.begin(), entries.end(), e) == entries.end()) entries.push_back(e);
  }
  s += "## Per generator entry\n\n| entry | generator | variant | walked | fell | time ran out | error | rate (95 % interval) |\n"
       "|---|---|---|---|---|---|---|---|\n";
  for (const std::string& e : entries) {
    for (const std::string& v : variants) {
      Counts c;
      std::string gen;
      for (const json& r : rs) {
        if (r.value("entry", "") != e || r.value("variant", "") != v) continue;
        gen = r.value("generator", "");
        count(c, r);
      }
      if (c.ran() + c.error > 0) s += "| " + e + " | " + gen + " | " + v + " | " + counts_row(c) + " |\n";
    }
  }
  s += "\n";

  // Falls by class.
  std::map<std::string, std::map<std::string, std::pair<int, int>>> falls;
  for (const json& r : rs) {
    if (r.value("outcome", "") != "fell") continue;
    auto& f = falls[r.value("variant", "")][fall_class(r)];
    ++f.first;
    if (r["fall"].value("after_last_step", false)) ++f.second;
  }
  if (!falls.empty()) {
    s += "## Falls by class\n\nWhere the tilt that ended in the fall started and the way the waist went over.\n\n"
         "| variant | fall | count | of which after the last step |\n|---|---|---|---|\n";
    for (const std::string& v : variants) {
      if (!falls.count(v)) continue;
      std::vector<std::pair<std::string, std::pair<int, int>>> rows(falls[v].begin(), falls[v].end());
      std::stable_sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) { return x.second.first > y.second.first; });
      for (const auto& [cls, n] : rows) s += "| " + v + " | " + cls + " | " + std::to_string(n.first) + " | " + std::to_string(n.second) + " |\n";
    }
    s += "\n";
  }

  s += scenarios_section(rs);
  s += phase_map_section(rs);

  int solver = 0;
  std::string first_solver;
  for (const json& r : rs) {
    if (r.value("solver_messages", 0) > 0) {
      if (solver++ == 0) first_solver = r.value("id", "") + ": " + r.value("message", "");
    }
  }
  if (solver > 0) s += "Simulator warnings in " + std::to_string(solver) + " cases (first: " + first_solver + ").\n\n";

  std::string errors;
  for (const json& r : rs) {
    if (!ran(r)) errors += "- `" + r.value("id", "") + "`: " + r.value("message", "") + "\n";
  }
  if (!errors.empty()) s += "## Errors\n\n" + errors + "\n";

  if (b) {
    s += "## Compared with `" + b->dir + "`\n\nPaired on the case ids both folders ran: walked by both, by this folder "
         "only (A), by `" + b->dir + "` only (B), by neither; two-sided exact McNemar p-value.\n\n";
    std::map<std::string, bool> other;
    for (const json& r : b->results) {
      if (ran(r)) other[r.value("id", "")] = walked(r);
    }
    s += "| variant | cases | A walked | B walked | both | A only | B only | neither | McNemar p |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const std::string& v : variants) {
      Paired p;
      int n = 0, wa = 0, wb = 0;
      for (const json& r : rs) {
        if (r.value("variant", "") != v || !ran(r)) continue;
        const auto it = other.find(r.value("id", ""));
        if (it == other.end()) continue;
        ++n;
        const bool x = walked(r), y = it->second;
        wa += x;
        wb += y;
        if (x && y) ++p.both;
        else if (x) ++p.only_a;
        else if (y) ++p.only_b;
        else ++p.neither;
      }
      if (n > 0) s += "| " + v + " | " + std::to_string(n) + " | " + std::to_string(wa) + " | " + std::to_string(wb) + " | " + paired_row(p) + " |\n";
    }
    s += "\n";
  }
  for (const std::string& f : figures) s += "![" + f + "](" + f + ")\n\n";
  return s;
}

std::vector<std::string> write_report_figures(const ReportInput& a, const std::string& out_dir) {
  std::vector<std::string> written;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError(out_dir + ": cannot create the report folder (" + ec.message() + ")");
  std::vector<plot::RateInterval> rates;
  for (const std::string& v : variants_in_order(a.results)) {
    Counts c;
    for (const json& r : a.results) {
      if (r.value("variant", "") == v) count(c, r);
    }
    if (c.ran() == 0) continue;
    const RateInterval ri = wilson_interval(c.walked, c.ran());
    plot::RateInterval pr;
    pr.label = v;
    pr.successes = c.walked;
    pr.trials = c.ran();
    pr.low = ri.low;
    pr.high = ri.high;
    rates.push_back(pr);
  }
  if (!rates.empty()) {
    plot::Figure f = plot::rate_figure(rates, "walked rate per variant, 95 % Wilson intervals (" + a.manifest.value("suite", std::string("?")) + ")");
    f.save_png(out_dir + "/rates.png");
    written.push_back("rates.png");
  }
  // One phase map figure per variant, a panel per (entry, foot, noise setting).
  std::map<std::string, std::map<std::string, std::map<std::pair<double, double>, plot::PhaseMapCell>>> maps;
  std::map<std::string, std::vector<std::string>> order;
  for (const json& r : a.results) {
    if (!r.contains("phase_map") || !ran(r)) continue;
    const std::string v = r.value("variant", "");
    const json& pm = r["phase_map"];
    const std::string k = r.value("entry", "") + ", " + pm.value("foot", "") + " foot, " +
                          (pm.value("noise", false) ? "sensor noise" : "noise-free");
    if (!maps[v].count(k)) order[v].push_back(k);
    const double h = pm["block_height_m"].get<double>(), p = pm["phase"].get<double>();
    plot::PhaseMapCell& c = maps[v][k][{h, p}];
    c.height_m = h;
    c.phase = p;
    c.walked += walked(r);
    c.total += 1;
  }
  for (const std::string& v : variants_in_order(a.results)) {
    if (!maps.count(v)) continue;
    std::vector<plot::PhaseMapPanel> ps;
    for (std::size_t i = 0; i < order[v].size() && i < 4; ++i) {
      plot::PhaseMapPanel p;
      p.title = order[v][i];
      for (const auto& [k, c] : maps[v][order[v][i]]) p.cells.push_back(c);
      ps.push_back(p);
    }
    const std::string name = "phase_map_" + v + ".png";
    plot::Figure f = plot::phase_map_figure(ps, "collision phase map, " + v + ": walked rate (" + a.manifest.value("suite", std::string("?")) + ")");
    f.save_png(out_dir + "/" + name);
    written.push_back(name);
  }
  return written;
}

}  // namespace biped::sweep
