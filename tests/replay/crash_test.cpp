// Crash safety: `biped walk` (the real binary) is killed with SIGKILL halfway through a walk;
// `biped recover` rewrites its truncated log into one the reference reader (@mcap/core under
// Node.js) accepts, holding all but at most 0.5 s of the simulated time the process had reached.
//
// How far the killed process got is measured independently of its log: the child's stderr is
// a pseudo-terminal, so `biped walk` prints its progress line ("t = 4.10 / 8.00 s", every 0.1 s
// of simulated time) and the last one printed is a lower bound of the time it reached. The last
// /sensors time in the truncated file (read by the project's fallback scan) is another.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "recorder/mcap_reader.h"
#include "replay/replay.h"

namespace biped::replay {
namespace {

namespace fs = std::filesystem;

// The last "t = X" of the progress text, or -1.
double last_progress_time(const std::string& text) {
  const std::size_t p = text.rfind("t = ");
  if (p == std::string::npos) return -1.0;
  char* end = nullptr;
  const double t = std::strtod(text.c_str() + p + 4, &end);
  return end == text.c_str() + p + 4 ? -1.0 : t;
}

// Reads what the child printed, until nothing comes for timeout_ms or after max_reads reads (the
// walk prints faster than it can be drained to its end: the poll loop reads a little at a time).
void drain(int fd, std::string* text, int timeout_ms, int max_reads = 1 << 30) {
  pollfd pfd{fd, POLLIN, 0};
  for (int reads = 0; reads < max_reads && ::poll(&pfd, 1, timeout_ms) > 0; ++reads) {
    char buf[4096];
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) break;  // EIO once the child's side is closed
    text->append(buf, static_cast<std::size_t>(n));
  }
}

std::uint64_t last_sensors_time_ns(const std::string& path, std::uint32_t* chunks, bool* indexed) {
  recorder::McapReader r;
  r.open(path);
  *chunks = static_cast<std::uint32_t>(r.chunks().size());
  *indexed = r.indexed();
  const recorder::ChannelInfo* c = r.find_channel("/sensors");
  if (c == nullptr) return 0;
  std::uint64_t last = 0;
  r.read_messages([&](const recorder::MessageView& m) {
    if (m.channel_id == c->id) last = std::max(last, m.log_time_ns);
  });
  return last;
}

TEST(CrashSafety, WalkKilledHalfwayIsRecoveredIntoALogTheReferenceReaderAccepts) {
  const std::string biped = std::string(BIPED_BINARY_DIR) + "/app/biped";
  ASSERT_TRUE(fs::exists(biped)) << biped;
  const std::string dir = std::string(BIPED_BINARY_DIR) + "/tests/replay/scratch/crash";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string log = dir + "/walk.mcap";
  const std::string scenario = std::string(BIPED_SOURCE_DIR) + "/data/scenarios/flat.yaml";
  constexpr double kDuration_s = 16.0;
  constexpr double kKillAt_s = 4.0;

  // A pseudo-terminal for the child's stderr (so that it prints its progress).
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const std::string slave_name = ::ptsname(master);

  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setsid();
    const int slave = ::open(slave_name.c_str(), O_RDWR);
    const int devnull = ::open("/dev/null", O_WRONLY);
    if (slave < 0 || devnull < 0) ::_exit(126);
    ::dup2(slave, STDERR_FILENO);
    ::dup2(devnull, STDOUT_FILENO);
    ::close(master);
    ::execl(biped.c_str(), biped.c_str(), "walk", "--scenario", scenario.c_str(), "--out", dir.c_str(), "--set",
            "walk.steps=6", "--set", "duration_s=16", "--no-plots", static_cast<char*>(nullptr));
    ::_exit(127);
  }

  // Poll the progress and the log's size; kill once halfway and the log holds a few chunks.
  std::string progress;
  std::uintmax_t size = 0;
  bool killed = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(40);
  while (std::chrono::steady_clock::now() < deadline) {
    drain(master, &progress, 5, 1);
    std::error_code ec;
    size = fs::file_size(log, ec);
    if (ec) size = 0;
    if (last_progress_time(progress) >= kKillAt_s && size > 100000) {
      ::kill(pid, SIGKILL);
      killed = true;
      break;
    }
    int st = 0;
    if (::waitpid(pid, &st, WNOHANG) == pid) {
      ::close(master);
      FAIL() << "biped walk ended before it was killed (status " << st << "), progress: " << progress;
    }
  }
  if (!killed) ::kill(pid, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  drain(master, &progress, 50);  // whatever it printed before dying
  ::close(master);
  ASSERT_TRUE(killed) << "no progress past " << kKillAt_s << " s within 40 s; progress: " << progress;
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "status " << status;
  const double reached_progress_s = last_progress_time(progress);
  ASSERT_GE(reached_progress_s, kKillAt_s);
  ASSERT_LT(reached_progress_s, kDuration_s);

  // The truncated log: no summary, a few complete chunks found by the fallback scan.
  std::uint32_t chunks = 0;
  bool indexed = true;
  const std::uint64_t truncated_last_ns = last_sensors_time_ns(log, &chunks, &indexed);
  EXPECT_FALSE(indexed) << "the killed walk's log has a summary";
  EXPECT_GE(chunks, 3u);
  const double reached_s = std::max(reached_progress_s, static_cast<double>(truncated_last_ns) * 1e-9);

  // Recover.
  const std::string out = dir + "/recovered.mcap";
  const std::string cmd = "'" + biped + "' recover '" + log + "' '" + out + "' > '" + dir + "/recover.txt' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::uint32_t out_chunks = 0;
  bool out_indexed = false;
  const std::uint64_t recovered_last_ns = last_sensors_time_ns(out, &out_chunks, &out_indexed);
  EXPECT_TRUE(out_indexed);
  EXPECT_EQ(recovered_last_ns, truncated_last_ns) << "recover dropped intact messages";
  const double recovered_s = static_cast<double>(recovered_last_ns) * 1e-9;
  EXPECT_GE(recovered_s, reached_s - 0.5) << "progress reached " << reached_progress_s << " s, log holds "
                                          << recovered_s << " s";
  EXPECT_GT(recovered_s, 1.0);
  std::printf("killed at >= %.2f s simulated (progress %.2f s, truncated log %.3f s, %u chunks, %ju bytes); "
              "recovered log ends at %.3f s\n",
              reached_s, reached_progress_s, static_cast<double>(truncated_last_ns) * 1e-9, chunks, size, recovered_s);

  // The reference reader accepts the recovered log and sees the same messages.
  const std::string json_path = out + ".ref.json";
  const std::string node = "node '" + std::string(BIPED_SOURCE_DIR) + "/tests/recorder/node/read_mcap.js' '" + out +
                           "' > '" + json_path + "' 2> '" + json_path + ".err'";
  const int node_rc = std::system(node.c_str());
  ASSERT_EQ(node_rc, 0) << "reference reader rejected " << out
                        << " (install it with: npm ci --prefix tests/recorder/node); see " << json_path << ".err";
  std::ifstream in(json_path);
  const nlohmann::json ref = nlohmann::json::parse(in);
  recorder::McapReader ours;
  ours.open(out);
  EXPECT_EQ(ref["messages"].size(), ours.statistics().message_count);
  EXPECT_EQ(ref["stream"]["messages"].get<std::uint64_t>(), ours.statistics().message_count);
  EXPECT_TRUE(ref["stream"]["footer"].get<bool>());
  EXPECT_TRUE(ref["stream"]["done"].get<bool>());
  std::uint64_t ref_last_ns = 0;
  for (const auto& m : ref["messages"]) ref_last_ns = std::max<std::uint64_t>(ref_last_ns, std::stoull(m["log_time"].get<std::string>()));
  EXPECT_GE(static_cast<double>(ref_last_ns) * 1e-9, reached_s - 0.5);
  fs::remove(json_path);

  // The recovered log still replays bit for bit.
  ReplayOptions o;
  o.log_path = out;
  const ReplayResult r = replay_log(o);
  EXPECT_TRUE(r.identical) << format_replay(r);
  EXPECT_GE(r.ticks, static_cast<std::uint64_t>((reached_s - 0.5) / 0.005));
}

}  // namespace
}  // namespace biped::replay
