// `biped sweep report`: Markdown tables and PNG figures from a results folder.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace biped::sweep {

/// What the report is made of: a results folder, and optionally a second one to compare with.
struct ReportInput {
  std::string dir;
  nlohmann::ordered_json manifest;
  std::vector<nlohmann::ordered_json> results;
};

/// Reads DIR/sweep.json and DIR/results.jsonl; throws InputError naming the file when either is
/// missing or malformed.
ReportInput read_report_input(const std::string& dir);

/// How a fall went, from a result line's `fall`: "forward", "backward", "sideways in single
/// support, over the stance foot's outer edge", "sideways in single support, toward the swinging
/// foot" or "sideways, started in PHASE".
std::string fall_class(const nlohmann::ordered_json& result);

/// The Markdown report: rates per variant (95 % Wilson intervals) overall and per seed set, each
/// variant paired against the first on the same cases (exact McNemar), per generator entry, falls
/// by class, the scenario cases' collision table, the phase map, errors. With `compare`: A against
/// B paired on the case ids both ran. `figures` lists the PNG file names to link.
std::string report_markdown(const ReportInput& a, const ReportInput* compare, const std::vector<std::string>& figures);

/// Writes the figures into `out_dir`: rates.png (every variant's rate with its interval) and,
/// for each variant with phase-map cases, phase_map_VARIANT.png (walked rate over block height x
/// phase, a panel per entry, foot and noise setting, at most 4). Returns the file names written.
std::vector<std::string> write_report_figures(const ReportInput& a, const std::string& out_dir);

}  // namespace biped::sweep
