// bench_mujoco: the speed of ODE and of MuJoCo on the same robot, in the same process and the
// same run, as a ratio. Both simulate the HRP-2-like model of data/hrp2/hrp2.urdf standing still
// in half-sitting with position servos holding it: free-floating waist, the two sole boxes on a
// ground plane (4 contact points each), a 1 ms physics step, one core, for the locked upper body
// (6 + 12 DoFs) and the full one (6 + 30). ODE is measured exactly as bench_sim does
// (bench/ode_standing.h: sim::Simulation with the default stepper); MuJoCo runs mj_step on an MJCF model
// generated here from the parsed RobotModel. The runs of the two engines alternate, so that a
// change of the machine's load affects both; each figure is the best of N runs of T simulated s
// (models and worlds are built outside the timed part).
//
//   bench_mujoco [--seconds 10] [--repeats 3] [--write-mjcf DIR]
//
// --write-mjcf writes the generated models (DIR/hrp2_locked.xml, DIR/hrp2_full.xml), e.g. to look
// at them in MuJoCo's `simulate`. MuJoCo (Debian's libmujoco-dev) is an optional dependency of this
// benchmark only: without it the program is built as a stub that says so (bench/CMakeLists.txt).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#if BIPED_HAVE_MUJOCO

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "app/config.h"
#include "bench/bench_util.h"
#include "bench/ode_standing.h"
#include "robot/urdf_loader.h"

namespace {

using namespace biped;

/// The MuJoCo servos: position actuators, force kp (q_des - q) limited to the URDF effort
/// (forcerange), as ODE's servo motor is; plus joint damping. ODE's servo is an implicit velocity
/// motor (vel = 200 /s (q_des - q)), stable at any stiffness; MuJoCo's actuator spring is explicit,
/// and at a 1 ms step the wrists and the head (a few 1e-4 kg m^2 about their axes) need damping:
/// with neither damping nor armature the full model's upper body goes unstable and the robot falls
/// within seconds. Chosen:
/// - kp = 3000 N m/rad: under the 58 kg robot's weight the servos' largest error standing is
///   about 0.01 rad (printed), and the torques stay far below the effort limits (20 to 300 N m);
/// - joint damping 30 N m s/rad, which MuJoCo's Euler integrator applies implicitly, so it adds no
///   step-size limit of its own; with it the explicit spring is stable while kp / damping (here
///   100 /s, the order of ODE's 200 /s position gain) stays well below 2 / h = 2000 /s. The
///   damping is a passive joint force, not bounded by the effort limit (near zero standing still);
/// - no armature, so that the inertias are the URDF's, as in ODE.
/// MuJoCo's speed hardly depends on these: kp from 1000 to 10000 N m/rad, damping 3 or 30, or an
/// armature of 0.05 kg m^2 changed the standing figures by under 10 % (one Newton iteration per step
/// in every case).
struct ServoGains {
  double kp_nm_rad = 3000.0;
  double damping_nms_rad = 30.0;
  double armature_kgm2 = 0.0;
};

/// Writes MJCF's pos="x y z" quat="w x y z" of the pose X.
void write_pose(std::ostream& os, const Eigen::Isometry3d& X) {
  const Eigen::Vector3d p = X.translation();
  const Eigen::Quaterniond r(X.linear());
  os << "pos=\"" << p.x() << ' ' << p.y() << ' ' << p.z() << "\" quat=\"" << r.w() << ' ' << r.x() << ' '
     << r.y() << ' ' << r.z() << '"';
}

/// Generates the MJCF of `model` standing in the posture `q_rad` (kJointNames order) with its
/// soles on the plane z = 0. Written from the RobotModel rather than through MuJoCo's own URDF
/// import, which fixes the root link to the world: here the waist has a free joint.
/// Every body sits at its pose in `q_rad` and every hinge has ref = its angle there, so that
/// qpos0 is the posture and MuJoCo's hinge angles read in URDF convention. With `lock_upper_body`
/// the upper-body links are bodies without joints (welded to their parent at `q_rad`), as the ODE
/// simulation fuses them into the waist.
std::string robot_mjcf(const RobotModel& model, const std::array<double, kNumJoints>& q_rad,
                       bool lock_upper_body, const ServoGains& gains) {
  const std::size_t nl = model.links.size();
  std::vector<std::vector<int>> children(nl);
  for (std::size_t l = 1; l < nl; ++l) {
    const Joint& j = model.joints[static_cast<std::size_t>(model.links[l].parent_joint)];
    children[static_cast<std::size_t>(j.parent_link)].push_back(static_cast<int>(l));
  }

  // Spawn height as the simulator's place_initial: the lowest corner of either sole box on z = 0.
  const std::vector<Eigen::Isometry3d> X_W = link_poses(model, Eigen::Isometry3d::Identity(), q_rad);
  double lowest_m = 1e9;
  for (const char* sole : {FrameNames::kRightSole, FrameNames::kLeftSole}) {
    const int l = model.frame(sole).link;
    for (const Geometry& g : model.links[static_cast<std::size_t>(l)].collisions) {
      if (g.type != Geometry::Type::kBox) continue;
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner(((c & 1) ? 0.5 : -0.5) * g.box_size_m.x(),
                                     ((c & 2) ? 0.5 : -0.5) * g.box_size_m.y(),
                                     ((c & 4) ? 0.5 : -0.5) * g.box_size_m.z());
        lowest_m = std::min(lowest_m, (X_W[static_cast<std::size_t>(l)] * (g.X_LG * corner)).z());
      }
    }
  }
  Eigen::Isometry3d X_W_waist = Eigen::Isometry3d::Identity();
  X_W_waist.translation().z() = -lowest_m;

  std::ostringstream os;
  os.precision(12);
  // Robot geoms collide only with the floor (contype 1 & the floor's conaffinity 1), never with
  // each other, as in the ODE simulation (robot space against environment space). Friction 1.0,
  // pyramidal cones (MuJoCo's default, condim 3), like ODE's dContactApprox1 with mu 1.0; the
  // contact softness is MuJoCo's default.
  os << "<mujoco model=\"" << model.name << (lock_upper_body ? "_locked" : "_full") << "\">\n"
     << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
     << "  <option timestep=\"0.001\" gravity=\"0 0 -9.81\" integrator=\"Euler\"/>\n"
     << "  <default>\n"
     << "    <geom contype=\"1\" conaffinity=\"0\" friction=\"1 0.005 0.0001\"/>\n"
     << "    <joint type=\"hinge\" limited=\"true\" damping=\"" << gains.damping_nms_rad << "\" armature=\""
     << gains.armature_kgm2 << "\"/>\n"
     << "    <position kp=\"" << gains.kp_nm_rad << "\" forcelimited=\"true\"/>\n"
     << "  </default>\n"
     << "  <worldbody>\n"
     << "    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" contype=\"0\" conaffinity=\"1\"/>\n";
  std::ostringstream actuators;
  actuators.precision(12);
  // Depth-first over the tree; `X_PB` is the body's pose in its parent body.
  auto emit = [&](auto&& self, int link, const Eigen::Isometry3d& X_PB, int depth) -> void {
    const Link& lk = model.links[static_cast<std::size_t>(link)];
    const std::string pad(static_cast<std::size_t>(2 * depth + 4), ' ');
    os << pad << "<body name=\"" << lk.name << "\" ";
    write_pose(os, X_PB);
    os << ">\n";
    const Eigen::Matrix3d& I = lk.inertia_kgm2;
    os << pad << "  <inertial pos=\"" << lk.com_m.x() << ' ' << lk.com_m.y() << ' ' << lk.com_m.z()
       << "\" mass=\"" << lk.mass_kg << "\" fullinertia=\"" << I(0, 0) << ' ' << I(1, 1) << ' ' << I(2, 2)
       << ' ' << I(0, 1) << ' ' << I(0, 2) << ' ' << I(1, 2) << "\"/>\n";
    if (lk.parent_joint < 0) {
      os << pad << "  <freejoint name=\"root\"/>\n";
    } else {
      const Joint& j = model.joints[static_cast<std::size_t>(lk.parent_joint)];
      if (j.type == Joint::Type::kRevolute && !(lock_upper_body && is_upper_body_link(model, link))) {
        const double q = q_rad[static_cast<std::size_t>(j.actuated_index)];
        os << pad << "  <joint name=\"" << j.name << "\" axis=\"" << j.axis.x() << ' ' << j.axis.y() << ' '
           << j.axis.z() << "\" range=\"" << j.lower_rad << ' ' << j.upper_rad << "\" ref=\"" << q
           << "\"/>\n";
        actuators << "    <position name=\"" << j.name << "\" joint=\"" << j.name << "\" forcerange=\""
                  << -j.effort_nm << ' ' << j.effort_nm << "\"/>\n";
      }
    }
    for (const Geometry& g : lk.collisions) {
      os << pad << "  <geom ";
      switch (g.type) {
        case Geometry::Type::kBox:  // MuJoCo: half sizes
          os << "type=\"box\" size=\"" << 0.5 * g.box_size_m.x() << ' ' << 0.5 * g.box_size_m.y() << ' '
             << 0.5 * g.box_size_m.z() << "\" ";
          break;
        case Geometry::Type::kCylinder:  // along local z in both; MuJoCo: radius, half length
          os << "type=\"cylinder\" size=\"" << g.radius_m << ' ' << 0.5 * g.length_m << "\" ";
          break;
        case Geometry::Type::kCapsule:
          os << "type=\"capsule\" size=\"" << g.radius_m << ' ' << 0.5 * g.length_m << "\" ";
          break;
        case Geometry::Type::kSphere:
          os << "type=\"sphere\" size=\"" << g.radius_m << "\" ";
          break;
      }
      write_pose(os, g.X_LG);
      os << "/>\n";
    }
    for (int c : children[static_cast<std::size_t>(link)]) {
      const Joint& j =
          model.joints[static_cast<std::size_t>(model.links[static_cast<std::size_t>(c)].parent_joint)];
      Eigen::Isometry3d X_PC = j.X_PJ;
      if (j.type == Joint::Type::kRevolute) {
        X_PC.rotate(Eigen::AngleAxisd(q_rad[static_cast<std::size_t>(j.actuated_index)], j.axis));
      }
      self(self, c, X_PC, depth + 1);
    }
    os << pad << "</body>\n";
  };
  emit(emit, 0, X_W_waist, 0);
  os << "  </worldbody>\n  <actuator>\n" << actuators.str() << "  </actuator>\n</mujoco>\n";
  return os.str();
}

/// Compiles MJCF text through MuJoCo's in-memory file system (no file is written).
/// Throws std::runtime_error with MuJoCo's message when the model does not compile.
mjModel* load_mjcf(const std::string& xml) {
  const char* name = "robot.xml";
  auto vfs = std::make_unique<mjVFS>();  // about 2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("mj_makeEmptyFileVFS failed");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr)
    throw std::runtime_error(std::string("MuJoCo could not compile the generated MJCF: ") + error);
  return m;
}

/// One timed run of the robot standing still in MuJoCo.
struct MujocoStandingRun {
  double sim_per_wall = 0.0;         ///< simulated s per wall-clock s
  double sim_per_cpu = 0.0;          ///< simulated s per CPU s of this thread
  double waist_height_m = 0.0;       ///< waist link origin above the ground at the end
  int contacts = 0;                  ///< d->ncon after the last step
  double max_joint_error_rad = 0.0;  ///< largest |q - q_des| over the hinges at the end
  int warnings = 0;  ///< MuJoCo warnings raised (contact or constraint buffers full, instability)
};

/// Simulates `seconds` from qpos0 (the standing posture) with every servo holding its qpos0 angle;
/// `waist_body` is the waist's body id.
MujocoStandingRun mujoco_standing_run(const mjModel* m, int waist_body, double seconds) {
  mjData* d = mj_makeData(m);
  for (int a = 0; a < m->nu; ++a) d->ctrl[a] = m->qpos0[m->jnt_qposadr[m->actuator_trnid[2 * a]]];
  const auto steps = static_cast<long>(std::llround(seconds / m->opt.timestep));
  const double t0 = bench::now_s();
  const double c0 = bench::thread_cpu_s();
  for (long k = 0; k < steps; ++k) mj_step(m, d);
  const double wall = bench::now_s() - t0;
  const double cpu = bench::thread_cpu_s() - c0;
  MujocoStandingRun r;
  r.sim_per_wall = d->time / wall;
  r.sim_per_cpu = d->time / cpu;
  r.waist_height_m = d->xpos[3 * waist_body + 2];
  r.contacts = d->ncon;
  for (int a = 0; a < m->nu; ++a) {
    const int adr = m->jnt_qposadr[m->actuator_trnid[2 * a]];
    r.max_joint_error_rad = std::max(r.max_joint_error_rad, std::fabs(d->qpos[adr] - d->ctrl[a]));
  }
  for (int w = 0; w < mjNWARNING; ++w) r.warnings += d->warning[w].number;
  mj_deleteData(d);
  return r;
}

/// Best (largest) figures over the runs of one engine and mode, and every run's wall figure.
struct Best {
  double wall = 0.0;
  double cpu = 0.0;
  double waist_height_m = 0.0;  ///< of the last run
  int contacts = 0;             ///< of the last run
  bool fell = false;            ///< in any run
  std::string all;

  void add(double sim_per_wall, double sim_per_cpu, double waist_height_m_now, int contacts_now) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%.2f", all.empty() ? "" : " ", sim_per_wall);
    all += buf;
    wall = std::max(wall, sim_per_wall);
    cpu = std::max(cpu, sim_per_cpu);
    waist_height_m = waist_height_m_now;
    contacts = contacts_now;
    fell = fell || waist_height_m_now < bench::kFallenWaistHeight_m;
  }
};

int usage() {
  std::fprintf(stderr, "usage: bench_mujoco [--seconds S] [--repeats N] [--write-mjcf DIR]\n");
  return 2;
}

/// One upper-body mode: the ODE setting and the MuJoCo model of it.
struct Mode {
  sim::UpperBody upper_body;
  const char* name;
  std::unique_ptr<mjModel, decltype(&mj_deleteModel)> mujoco{nullptr, &mj_deleteModel};
  int waist_body = -1;  ///< MuJoCo body id of the waist
};

/// Generates, optionally writes, and compiles the MuJoCo model of `mode`, and checks its DoFs.
void build_mujoco_model(const RobotModel& model, const std::string& mjcf_dir, Mode& mode) {
  const bool locked = mode.upper_body == sim::UpperBody::kLocked;
  const std::string xml = robot_mjcf(model, half_sitting_posture(), locked, ServoGains{});
  if (!mjcf_dir.empty()) {
    const std::string path = mjcf_dir + "/hrp2_" + mode.name + ".xml";
    std::ofstream out(path);
    out << xml;
    if (!out) throw std::runtime_error("cannot write " + path);
    std::printf("(wrote %s)\n", path.c_str());
  }
  mode.mujoco.reset(load_mjcf(xml));
  const mjModel* m = mode.mujoco.get();
  // The free waist and the simulated hinges: 6 + 12 locked, 6 + 30 full, as in ODE.
  const int dofs = 6 + (locked ? 2 * JointIndex::kLegJoints : kNumJoints);
  if (m->nv != dofs || m->nu != dofs - 6) {
    throw std::runtime_error("the generated " + std::string(mode.name) + " model has " +
                             std::to_string(m->nv) + " DoFs and " + std::to_string(m->nu) +
                             " actuators, expected " + std::to_string(dofs) + " and " +
                             std::to_string(dofs - 6));
  }
  mode.waist_body = mj_name2id(m, mjOBJ_BODY, model.links[0].name.c_str());
}

int run(double seconds, int repeats, const std::string& mjcf_dir) {
  if (mj_version() != mjVERSION_HEADER) {
    throw std::runtime_error("the MuJoCo library (" + std::to_string(mj_version()) +
                             ") does not match its header (" + std::to_string(mjVERSION_HEADER) + ")");
  }
  const RobotModel model = load_urdf_file(biped::app::project_data_dir() + "/hrp2/hrp2.urdf");
  Mode modes[] = {{sim::UpperBody::kLocked, "locked"}, {sim::UpperBody::kFull, "full"}};
  for (Mode& mode : modes) build_mujoco_model(model, mjcf_dir, mode);

  const std::string stepper = sim::SimParams{}.stepper;
  std::printf(
      "bench_mujoco: standing, half-sitting, servos holding; physics step 1 ms, one core;\n"
      "              ODE (sim::Simulation, %s) and MuJoCo %s (mj_step, Euler) alternating,\n"
      "              %.1f s simulated, best of %d (load average %.2f)\n",
      stepper.c_str(), mj_versionString(), seconds, repeats, bench::load_average_1min());
  std::printf("%-12s %-8s %5s %14s %14s %10s %9s %s\n", "upper_body", "engine", "dofs", "best sim s/s",
              "sim s/CPU s", "waist z m", "contacts", "all runs (wall)");
  for (const Mode& mode : modes) {
    const mjModel* m = mode.mujoco.get();
    Best ode, mj;
    double max_joint_error_rad = 0.0;
    int warnings = 0;
    for (int r = 0; r < repeats; ++r) {
      const bench::OdeStandingRun o = bench::ode_standing_run(model, mode.upper_body, stepper, seconds);
      ode.add(o.sim_per_wall, o.sim_per_cpu, o.waist_height_m, o.contacts);
      const MujocoStandingRun u = mujoco_standing_run(m, mode.waist_body, seconds);
      mj.add(u.sim_per_wall, u.sim_per_cpu, u.waist_height_m, u.contacts);
      max_joint_error_rad = std::max(max_joint_error_rad, u.max_joint_error_rad);
      warnings += u.warnings;
    }
    std::printf("%-12s %-8s %5d %14.2f %14.2f %10.3f %9d %s\n", mode.name, "ode", m->nv, ode.wall, ode.cpu,
                ode.waist_height_m, ode.contacts, ode.all.c_str());
    std::printf("%-12s %-8s %5d %14.2f %14.2f %10.3f %9d %s\n", mode.name, "mujoco", m->nv, mj.wall, mj.cpu,
                mj.waist_height_m, mj.contacts, mj.all.c_str());
    std::printf(
        "%-12s ODE / MuJoCo %.2f (wall), %.2f (CPU); MuJoCo servos' largest error %.4f rad, %d warnings\n",
        mode.name, ode.wall / mj.wall, ode.cpu / mj.cpu, max_joint_error_rad, warnings);
    // A robot that fell would measure a different workload: say so, here and in the RESULT line.
    const char* fell = ode.fell ? (mj.fell ? "ode,mujoco" : "ode") : (mj.fell ? "mujoco" : nullptr);
    if (fell != nullptr)
      std::fprintf(stderr, "warning: the robot fell (%s, %s upper body)\n", fell, mode.name);
    std::printf("RESULT mujoco_ratio upper_body=%s stepper=%s ode=%.2f mujoco=%.2f ratio=%.2f%s%s\n", mode.name,
                stepper.c_str(), ode.wall, mj.wall, ode.wall / mj.wall, fell ? " fell=" : "", fell ? fell : "");
  }
  std::printf("(load average at the end %.2f)\n", bench::load_average_1min());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 10.0;
  int repeats = 3;
  std::string mjcf_dir;
  for (int i = 1; i < argc; i += 2) {
    if (i + 1 >= argc) return usage();
    if (std::strcmp(argv[i], "--seconds") == 0)
      seconds = std::atof(argv[i + 1]);
    else if (std::strcmp(argv[i], "--repeats") == 0)
      repeats = std::atoi(argv[i + 1]);
    else if (std::strcmp(argv[i], "--write-mjcf") == 0)
      mjcf_dir = argv[i + 1];
    else
      return usage();
  }
  if (!(seconds > 0.0) || repeats < 1) return usage();
  try {
    return run(seconds, repeats, mjcf_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_mujoco: %s\n", e.what());
    return 1;
  }
}

#else  // !BIPED_HAVE_MUJOCO

int main() {
  std::printf(
      "bench_mujoco: MuJoCo not installed (libmujoco-dev; found by bench/CMakeLists.txt at configure\n"
      "              time): only bench_sim measures ODE\n");
  std::printf("RESULT mujoco_ratio mujoco=absent\n");
  return 0;
}

#endif
