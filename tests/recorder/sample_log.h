// Test helper: writes small but representative MCAP logs with the project's writer (several
// channels of every field type, many chunks, metadata, an attachment), and runs the reference
// Node.js reader.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "recorder/mcap_writer.h"
#include "recorder/message.h"

namespace biped::recorder::test {

/// The bytes of a file (empty when unreadable).
inline std::vector<std::uint8_t> slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Writes the first n bytes of b to path (created or truncated): a damaged or cut copy of a log.
inline void spit(const std::string& path, const std::vector<std::uint8_t>& b, std::size_t n) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(n));
}

inline double from_bits(std::uint64_t b) {
  double d;
  std::memcpy(&d, &b, 8);
  return d;
}
inline std::uint64_t to_bits(double d) {
  std::uint64_t b;
  std::memcpy(&b, &d, 8);
  return b;
}

/// A scratch folder under the build tree, emptied on creation.
inline std::string scratch_dir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(BIPED_BINARY_DIR) / "test_scratch" / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

/// Layout with every field type.
inline MessageSpec all_types_spec() {
  MessageSpec s;
  s.topic = "/all";
  s.schema_name = "biped_test/AllTypes";
  s.fields = {{"tick", FieldType::kUint64, 0, ""},
              {"x_m", FieldType::kFloat64, 0, "m"},
              {"q_rad", FieldType::kFloat64, 7, "rad"},
              {"i64", FieldType::kInt64, 0, ""},
              {"i32", FieldType::kInt32, 0, ""},
              {"u32", FieldType::kUint32, 0, ""},
              {"u8", FieldType::kUint8, 0, ""},
              {"flag", FieldType::kBool, 0, ""},
              {"label", FieldType::kString, 0, ""}};
  return s;
}

/// Special doubles that must survive bit for bit.
inline std::vector<double> special_doubles() {
  return {0.0,
          -0.0,
          1.0,
          -1.5,
          std::numeric_limits<double>::denorm_min(),
          -std::numeric_limits<double>::denorm_min() * 12345,
          std::numeric_limits<double>::min() / 3,
          std::numeric_limits<double>::max(),
          std::numeric_limits<double>::lowest(),
          std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(),
          from_bits(0x7ff8000000000000ull),  // quiet NaN
          from_bits(0x7ff8dead0000beefull),  // quiet NaN with payload
          from_bits(0xfff0000000000001ull),  // signalling NaN, sign set
          0.1,
          1.0 / 3.0,
          6.02214076e23};
}

/// Message k of the all-types channel.
inline void build_all(MessageBuilder& b, std::uint64_t k) {
  const std::vector<double> sp = special_doubles();
  std::array<double, 7> q{};
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = sp[(k + i) % sp.size()];
  b.begin()
      .add_uint64(k == 3 ? std::numeric_limits<std::uint64_t>::max() : k * 1000003ull)
      .add_float64(sp[k % sp.size()] + (k >= sp.size() ? static_cast<double>(k) * 1e-3 : 0.0))
      .add_float64_array(q)
      .add_int64(k % 2 ? std::numeric_limits<std::int64_t>::min() + static_cast<std::int64_t>(k)
                       : -static_cast<std::int64_t>(k))
      .add_int32(k % 3 ? -2147483647 - 1 : static_cast<std::int32_t>(k))
      .add_uint32(0xFFFFFFFFu - static_cast<std::uint32_t>(k))
      .add_uint8(static_cast<std::uint8_t>(k * 7))
      .add_bool(k % 2 == 0)
      .add_string(k % 5 == 0 ? "" : "label \"" + std::to_string(k) + "\", ok\n\xce\xb1");
}

/// A second layout shaped like a sensor frame.
inline MessageSpec sensors_spec() {
  MessageSpec s;
  s.topic = "/sensors";
  s.schema_name = "biped_test/Sensors";
  s.fields = {{"tick", FieldType::kUint64, 0, ""},
              {"time_s", FieldType::kFloat64, 0, "s"},
              {"q_rad", FieldType::kFloat64, 30, "rad"},
              {"force_n", FieldType::kFloat64, 6, "N"}};
  return s;
}

inline void build_sensors(MessageBuilder& b, std::uint64_t k, double gain = 1.0) {
  std::array<double, 30> q{};
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = gain * std::sin(0.01 * k + 0.1 * i);
  std::array<double, 6> f{};
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = 300.0 * std::cos(0.02 * k + i);
  b.begin().add_uint64(k).add_float64(k * 0.005).add_float64_array(q).add_float64_array(f);
}

struct SampleLogOptions {
  std::uint64_t ticks = 1000;        ///< 5 ms ticks
  double gain = 1.0;                 ///< scales /sensors q_rad (to make diffs)
  McapWriterOptions writer;
};

/// Writes ticks of /sensors (every tick), /all (every 4th tick) and /events (a string channel
/// every 100 ticks), metadata and an attachment. Returns the number of messages.
inline std::uint64_t write_sample_log(const std::string& path, const SampleLogOptions& o = {}) {
  McapWriter w(o.writer);
  w.open(path);
  const std::uint16_t sensors = w.add_channel(sensors_spec());
  const std::uint16_t all = w.add_channel(all_types_spec());
  MessageSpec ev;
  ev.topic = "/events";
  ev.schema_name = "biped_test/Event";
  ev.fields = {{"tick", FieldType::kUint64, 0, ""}, {"what", FieldType::kString, 0, ""}};
  const std::uint16_t events = w.add_channel(ev);
  w.add_metadata("scenario", {{"name", "flat"}, {"seed", "42"}, {"text", "a: 1\nb: [2, 3]\n"}});
  w.add_metadata("build", {{"version", "test"}});
  std::vector<std::uint8_t> urdf;
  const std::string u = "<robot name=\"test\"/>\n";
  urdf.assign(u.begin(), u.end());
  w.add_attachment("robot.urdf", "application/xml", urdf, 0);
  MessageBuilder bs(sensors_spec()), ba(all_types_spec()), be(ev);
  std::uint64_t n = 0;
  for (std::uint64_t k = 0; k < o.ticks; ++k) {
    const std::uint64_t t = k * 5000000ull;
    build_sensors(bs, k, o.gain);
    w.write(sensors, t, t, bs.finish());
    ++n;
    if (k % 4 == 0) {
      build_all(ba, k / 4);
      w.write(all, t, t + 1, ba.finish());
      ++n;
    }
    if (k % 100 == 0) {
      be.begin().add_uint64(k).add_string("phase " + std::to_string(k / 100));
      w.write(events, t, t, be.finish());
      ++n;
    }
  }
  w.close();
  return n;
}

/// Runs the reference Node.js reader on `path`; returns its JSON text (fails the test on error).
inline std::string run_reference_reader(const std::string& path, int* exit_code) {
  const std::string script = std::string(BIPED_SOURCE_DIR) + "/tests/recorder/node/read_mcap.js";
  const std::string out = path + ".ref.json";
  const std::string cmd = "node '" + script + "' '" + path + "' > '" + out + "' 2> '" + out +
                          ".err'";
  const int rc = std::system(cmd.c_str());
  *exit_code = rc;
  std::ifstream in(out);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (rc != 0) {
    std::ifstream err(out + ".err");
    std::string e((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
    ADD_FAILURE() << "reference reader failed (exit " << rc << ") on " << path << ":\n" << e
                  << "\n(install with: npm ci --prefix tests/recorder/node)";
  }
  return text;
}

}  // namespace biped::recorder::test
