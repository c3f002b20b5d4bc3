// Calibration of a real recorded walk: a short closed-loop flat walk (app::run_walk, logged),
// calibrated from its log alone. The fitted foot mass is cross-checked against the model's
// sole-link mass, the swing labels against the simulator's ground truth (/truth, read here
// only: the calibration never reads it), and bad input (library and CLI) names the file.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "app/log_schema.h"
#include "app/params.h"
#include "app/scenario.h"
#include "app/walk_loop.h"
#include "calib/log_calibration.h"
#include "recorder/mcap_reader.h"
#include "recorder/mcap_writer.h"
#include "recorder/message.h"
#include "base/input_error.h"
#include "robot/urdf_loader.h"
#include "tests/support/probe_walks.h"

namespace biped::calib {
namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) {
  const std::string dir = std::string(BIPED_BINARY_DIR) + "/tests/calib/scratch/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string record(const std::string& name, const std::vector<std::string>& sets) {
  const std::string dir = scratch(name);
  std::vector<app::SetArg> s;
  for (const std::string& x : sets) s.push_back(app::parse_set_argument(x));
  const app::Scenario sc = app::load_scenario(std::string(BIPED_SOURCE_DIR) + "/data/scenarios/flat.yaml", s);
  const app::ParamSet params = app::load_params_for(sc);
  const RobotModel model = load_urdf_file(sc.robot.urdf_path);
  app::WalkOptions o;
  o.log_path = dir + "/walk.mcap";
  const app::WalkSummary sum = app::run_walk(sc, params, model, o);
  EXPECT_FALSE(sum.fell);
  return o.log_path;
}

// A flat walk of 4 steps (two swings per foot), recorded once for the whole test program.
const std::string& walk_log() {
  static const std::string log = record("walk", {"walk.steps=4", "duration_s=5.5"});
  return log;
}

double model_foot_mass_kg() {
  const RobotModel m = load_urdf_file(std::string(BIPED_SOURCE_DIR) + "/data/hrp2/hrp2.urdf");
  return m.links[static_cast<std::size_t>(m.frame(FrameNames::kRightSole).link)].mass_kg;
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

int run_cli(const std::string& args, std::string* output) {
  const std::string out_file = std::string(BIPED_BINARY_DIR) + "/tests/calib/scratch/cli_output.txt";
  const std::string cmd = "'" + std::string(BIPED_BINARY_DIR) + "/app/biped' " + args + " > '" + out_file + "' 2>&1";
  const int st = std::system(cmd.c_str());
  *output = file_bytes(out_file);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

using test_support::input_error_of;

TEST(LogCalibration, FlatWalkFitsTheModelFootMass) {
  const LogCalibration c = calibrate_from_logs({walk_log()});
  const double m = model_foot_mass_kg();
  for (const FootCalibration& f : c.feet) {
    SCOPED_TRACE(foot_name(f.foot));
    EXPECT_EQ(f.model_mass_kg, m);
    EXPECT_GE(f.swings, 2);
    EXPECT_GE(f.fit.sample_count, 100u);
    EXPECT_TRUE(f.fit.converged) << f.fit.termination;
    EXPECT_NEAR(f.fit.mass_kg, m, 0.10 * m);
    EXPECT_LT(f.fit.bias_sole_n.norm(), 2.0) << f.fit.bias_sole_n.transpose();
    EXPECT_LT(f.fit.residual_rms_n.maxCoeff(), c.current.vertical_detect_n / 6.0) << f.fit.residual_rms_n.transpose();
    EXPECT_GT(f.recommended.vertical_detect_n, 0.0);
    EXPECT_GT(f.recommended.vertical_release_n, 0.0);
    EXPECT_GT(f.recommended.horizontal_detect_m, 0.0);
    EXPECT_GT(f.recommended.horizontal_release_m, 0.0);
  }
  // The current values come from the log's params (data/params/controller.yaml).
  EXPECT_EQ(c.current.vertical_detect_n, 60.0);
  EXPECT_EQ(c.current.horizontal_detect_m, 0.012);
  EXPECT_EQ(c.swing_stiffness_n_m, 1500.0);
  // One set for both feet: the larger per field.
  EXPECT_EQ(c.recommended.vertical_detect_n,
            std::max(c.feet[0].recommended.vertical_detect_n, c.feet[1].recommended.vertical_detect_n));
  EXPECT_TRUE(c.warnings.empty());
  std::cout << format_calibration(c);
}

TEST(LogCalibration, NoisySensorsStillFitTheMass) {
  // Gaussian noise on every sensor (2 N on the forces, 1e-5 rad on the encoders): the default
  // 4-tick stencil keeps the acceleration noise from biasing the mass.
  const std::string log = record("noise", {"walk.steps=4", "duration_s=5.5", "sim.sensor_noise=true"});
  const LogCalibration c = calibrate_from_logs({log});
  const double m = model_foot_mass_kg();
  for (const FootCalibration& f : c.feet) {
    SCOPED_TRACE(foot_name(f.foot));
    EXPECT_NEAR(f.fit.mass_kg, m, 0.10 * m);
    EXPECT_LT(f.fit.residual_rms_n.maxCoeff(), c.current.vertical_detect_n / 6.0) << f.fit.residual_rms_n.transpose();
    EXPECT_GT(f.fit.residual_spread_n.z(), 1.0);  // the force noise is seen
  }
}

TEST(LogCalibration, SwingLabelsHaveNoContactInTheGroundTruth) {
  const LogSamples s = read_swing_samples(walk_log());
  recorder::McapReader r;
  r.open(walk_log());
  const recorder::ChannelInfo* ch = r.find_channel(app::Topics::kTruth);
  ASSERT_NE(ch, nullptr);
  const recorder::MessageDecoder dec(r.schema_of(ch->id)->data);
  std::map<std::uint64_t, std::array<double, 2>> contact_n;  // log time -> |truth contact force| per foot
  r.read_messages([&](const recorder::MessageView& m) {
    if (m.channel_id != ch->id) return;
    app::TruthRecord t;
    app::decode(dec.decode(m.data, m.size), t, app::visit_truth, ch->topic);
    auto norm = [](const std::array<double, 3>& f) { return std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]); };
    contact_n[m.log_time_ns] = {norm(t.right_contact_force_n), norm(t.left_contact_force_n)};
  });
  // /truth is logged every WalkOptions::truth_period_ticks: the samples at those ticks.
  const std::uint64_t period_ns = static_cast<std::uint64_t>(app::WalkOptions{}.truth_period_ticks) * kControlPeriod_ns;
  for (int f = 0; f < 2; ++f) {
    ASSERT_FALSE(s.time_s[static_cast<std::size_t>(f)].empty());
    std::size_t checked = 0;
    for (double t : s.time_s[static_cast<std::size_t>(f)]) {
      const auto t_ns = static_cast<std::uint64_t>(std::llround(t * 1e9));
      const auto it = contact_n.find(t_ns);
      if (t_ns % period_ns != 0) {
        EXPECT_EQ(it, contact_n.end()) << t;
        continue;
      }
      ASSERT_NE(it, contact_n.end()) << t;
      EXPECT_EQ(it->second[static_cast<std::size_t>(f)], 0.0) << foot_name(f) << " foot touches at " << t << " s";
      ++checked;
    }
    EXPECT_GE(4 * checked + 4, s.time_s[static_cast<std::size_t>(f)].size());
  }
}

TEST(LogCalibration, IsDeterministicAndPoolsLogs) {
  const LogCalibration a = calibrate_from_logs({walk_log()});
  const LogCalibration b = calibrate_from_logs({walk_log(), walk_log()});
  for (int f = 0; f < 2; ++f) {
    EXPECT_EQ(b.feet[static_cast<std::size_t>(f)].fit.sample_count, 2 * a.feet[static_cast<std::size_t>(f)].fit.sample_count);
    EXPECT_NEAR(b.feet[static_cast<std::size_t>(f)].fit.mass_kg, a.feet[static_cast<std::size_t>(f)].fit.mass_kg, 1e-9);
  }
  EXPECT_EQ(format_calibration(a), format_calibration(calibrate_from_logs({walk_log()})));
}

TEST(LogCalibration, BadInputNamesTheFile) {
  const std::string dir = scratch("bad");
  const std::string missing = dir + "/missing.mcap";
  EXPECT_NE(input_error_of([&] { calibrate_from_logs({missing}); }).find(missing), std::string::npos);

  const std::string text = dir + "/not_a_log.mcap";
  std::ofstream(text) << "this is not an MCAP file\n";
  EXPECT_NE(input_error_of([&] { calibrate_from_logs({text}); }).find(text), std::string::npos);

  // A valid MCAP file that is not a walk log.
  const std::string other = dir + "/other.mcap";
  {
    recorder::McapWriter w;
    w.open(other);
    w.add_metadata("something", {{"a", "b"}});
    w.close();
  }
  const std::string e = input_error_of([&] { calibrate_from_logs({other}); });
  EXPECT_NE(e.find(other), std::string::npos) << e;
  EXPECT_NE(e.find("params"), std::string::npos) << e;

  // A good log followed by a missing one: the missing one is named.
  EXPECT_NE(input_error_of([&] { calibrate_from_logs({walk_log(), missing}); }).find(missing), std::string::npos);
  EXPECT_THROW(calibrate_from_logs({}), InputError);
}

TEST(LogCalibration, StandingLogHasNoSwingSamples) {
  const std::string stand = record("stand", {"walk.steps=0", "duration_s=1.5"});
  const std::string e = input_error_of([&] { calibrate_from_logs({stand}); });
  EXPECT_NE(e.find(stand), std::string::npos) << e;
  EXPECT_NE(e.find("no free-swing samples"), std::string::npos) << e;
}

TEST(LogCalibration, CommandLine) {
  const std::string dir = scratch("cli");
  const std::string yaml = dir + "/thresholds.yaml";
  std::string out;
  ASSERT_EQ(run_cli("calib '" + walk_log() + "' --out '" + yaml + "'", &out), 0) << out;
  EXPECT_NE(out.find("right foot:"), std::string::npos) << out;
  EXPECT_NE(out.find("left foot:"), std::string::npos) << out;
  EXPECT_NE(out.find("URDF sole link"), std::string::npos) << out;
  EXPECT_NE(out.find("vertical_detect_n"), std::string::npos) << out;
  const std::string y = file_bytes(yaml);
  EXPECT_NE(y.find("#   " + walk_log()), std::string::npos) << y;
  EXPECT_NE(y.find("controller:\n  reactive:\n    vertical_detect_n: "), std::string::npos) << y;
  for (const char* k : {"vertical_release_n: ", "horizontal_detect_m: ", "horizontal_release_m: ", "sensor_foot_mass_kg: "}) {
    EXPECT_NE(y.find(k), std::string::npos) << k;
  }
  // The snippet is a parameter file the project's loader accepts, and the fitted mass in it is
  // the two feet's mean, what the controller's contact estimate then uses.
  EXPECT_NO_THROW(app::parse_param_text(y, yaml));
  const LogCalibration c = calibrate_from_logs({walk_log()});
  const double mass = app::parse_param_text(y, yaml).get_double("controller.reactive.sensor_foot_mass_kg");
  EXPECT_NEAR(mass, 0.5 * (c.feet[0].fit.mass_kg + c.feet[1].fit.mass_kg), 1e-5);
  EXPECT_NE(mass, c.feet[0].model_mass_kg);

  const std::string missing = dir + "/missing.mcap";
  EXPECT_EQ(run_cli("calib '" + missing + "'", &out), 2) << out;
  EXPECT_NE(out.find(missing), std::string::npos) << out;
  EXPECT_EQ(run_cli("calib", &out), 2) << out;
}

}  // namespace
}  // namespace biped::calib
