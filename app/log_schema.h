// The layout of a walk log: which channels exist and how each struct (sensor frame, command,
// telemetry, ground truth, event) maps to a flat ros1msg message. Built from the structs'
// visit functions, so a field added to a struct is logged, replayed and exported as is.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "controller/telemetry.h"
#include "recorder/message.h"
#include "base/input_error.h"
#include "robot/sensor_frame.h"

namespace biped::app {

/// Channel topics of a walk log.
struct Topics {
  static constexpr const char* kSensors = "/sensors";
  static constexpr const char* kCommand = "/command";
  static constexpr const char* kController = "/controller";
  static constexpr const char* kTruth = "/truth";
  static constexpr const char* kEvents = "/events";
};

/// Metadata record names of a walk log.
struct MetadataNames {
  static constexpr const char* kScenario = "scenario";     ///< name, source, effective YAML
  static constexpr const char* kParams = "params";         ///< every parameter after overrides
  /// "version": the parameter schema version of "params" (app/param_migrations.h); absent in
  /// logs written before versions.
  static constexpr const char* kParamSchema = "param_schema";
  static constexpr const char* kBuild = "build";           ///< version, git revision, compiler
  static constexpr const char* kRun = "run";               ///< seed, duration, mode
  static constexpr const char* kUrdfAttachment = "robot.urdf";
};

/// Contact points per foot in a truth record: the simulator's sim::kMaxTruthContacts (checked
/// where the record is filled from the simulator, in walk_loop.cpp), stated here so that the log
/// layout and reading do not include the simulator.
constexpr int kTruthRecordContacts = 16;

/// Ground truth flattened for logging: fixed-size arrays. Filled from sim::GroundTruth by the
/// walk loop. The pose of every link is in /tf (logs before it had them here as `link_poses`).
struct TruthRecord {
  std::uint64_t tick = 0;
  double time_s = 0.0;
  std::array<double, 3> waist_position_m{};
  std::array<double, 4> waist_orientation_wxyz{};
  std::array<double, 3> waist_velocity_m_s{};
  std::array<double, 3> waist_angular_velocity_rad_s{};
  std::array<double, 3> com_m{};
  std::array<double, 3> com_velocity_m_s{};
  std::array<double, 3> right_contact_force_n{};
  std::array<double, 3> left_contact_force_n{};
  std::array<double, 3> right_contact_torque_origin_nm{};
  std::array<double, 3> left_contact_torque_origin_nm{};
  std::array<double, 2> contact_count{};
  std::array<double, 3 * kTruthRecordContacts> right_contact_points_m{};
  std::array<double, 3 * kTruthRecordContacts> left_contact_points_m{};
  std::array<double, 2> zmp_m{};
  std::array<double, 7> right_sole_pose{};  ///< position (m), quaternion wxyz
  std::array<double, 7> left_sole_pose{};
};

template <class T, class V>
void visit_truth_fields(T& r, V&& v) {
  v("tick", "", r.tick);
  v("time_s", "s", r.time_s);
  v("waist_position_m", "m", r.waist_position_m);
  v("waist_orientation_wxyz", "", r.waist_orientation_wxyz);
  v("waist_velocity_m_s", "m/s", r.waist_velocity_m_s);
  v("waist_angular_velocity_rad_s", "rad/s", r.waist_angular_velocity_rad_s);
  v("com_m", "m", r.com_m);
  v("com_velocity_m_s", "m/s", r.com_velocity_m_s);
  v("right_contact_force_n", "N", r.right_contact_force_n);
  v("left_contact_force_n", "N", r.left_contact_force_n);
  v("right_contact_torque_origin_nm", "N m", r.right_contact_torque_origin_nm);
  v("left_contact_torque_origin_nm", "N m", r.left_contact_torque_origin_nm);
  v("contact_count", "", r.contact_count);
  v("right_contact_points_m", "m", r.right_contact_points_m);
  v("left_contact_points_m", "m", r.left_contact_points_m);
  v("zmp_m", "m", r.zmp_m);
  v("right_sole_pose", "m", r.right_sole_pose);
  v("left_sole_pose", "m", r.left_sole_pose);
}

// ---- generic mapping between visited structs and messages ----------------------------------

namespace detail {
template <class X>
struct is_std_array : std::false_type {};
template <class E, std::size_t N>
struct is_std_array<std::array<E, N>> : std::true_type {};
}  // namespace detail

/// Field specs of a struct, from its visit function.
template <class T, class Visit>
std::vector<recorder::FieldSpec> field_specs(const T& prototype, Visit visit) {
  std::vector<recorder::FieldSpec> fields;
  visit(prototype, [&](const char* name, const char* unit, const auto& f) {
    using F = std::decay_t<decltype(f)>;
    recorder::FieldSpec s;
    s.name = name;
    s.unit = unit;
    if constexpr (std::is_same_v<F, double>) {
      s.type = recorder::FieldType::kFloat64;
    } else if constexpr (std::is_same_v<F, std::uint64_t>) {
      s.type = recorder::FieldType::kUint64;
    } else if constexpr (std::is_same_v<F, std::int32_t>) {
      s.type = recorder::FieldType::kInt32;
    } else if constexpr (std::is_same_v<F, std::uint32_t>) {
      s.type = recorder::FieldType::kUint32;
    } else if constexpr (std::is_same_v<F, std::uint8_t>) {
      s.type = recorder::FieldType::kUint8;
    } else if constexpr (detail::is_std_array<F>::value || std::is_same_v<F, std::vector<double>>) {
      static_assert(std::is_same_v<typename F::value_type, double>, "arrays are logged as float64[N]");
      s.type = recorder::FieldType::kFloat64;
      s.array_len = f.size();
    } else {
      static_assert(sizeof(F) == 0, "unsupported field type");
    }
    fields.push_back(s);
  });
  return fields;
}

/// Encodes a struct into `b` (begin() .. finish()).
template <class T, class Visit>
const std::vector<std::uint8_t>& encode(recorder::MessageBuilder& b, const T& value, Visit visit) {
  b.begin();
  visit(value, [&](const char*, const char*, const auto& f) {
    using F = std::decay_t<decltype(f)>;
    if constexpr (std::is_same_v<F, double>) b.add_float64(f);
    else if constexpr (std::is_same_v<F, std::uint64_t>) b.add_uint64(f);
    else if constexpr (std::is_same_v<F, std::int32_t>) b.add_int32(f);
    else if constexpr (std::is_same_v<F, std::uint32_t>) b.add_uint32(f);
    else if constexpr (std::is_same_v<F, std::uint8_t>) b.add_uint8(f);
    else b.add_float64_array(f.data(), f.size());
  });
  return b.finish();
}

/// Decodes a message into a struct, field by field by name; every field must be present with
/// the same type and size. Throws InputError naming the topic and field otherwise.
template <class T, class Visit>
void decode(const recorder::DecodedMessage& m, T& value, Visit visit, const std::string& topic) {
  visit(value, [&](const char* name, const char*, auto& f) {
    using F = std::decay_t<decltype(f)>;
    const recorder::DecodedField* d = m.find(name);
    if (d == nullptr) throw InputError("log channel " + topic + ": field '" + name + "' is missing");
    auto bits_to_double = [](std::uint64_t u) {
      double x;
      static_assert(sizeof x == sizeof u);
      std::memcpy(&x, &u, sizeof x);
      return x;
    };
    if constexpr (std::is_same_v<F, double>) {
      if (d->type != recorder::FieldType::kFloat64 || d->raw.size() != 1) throw InputError("log channel " + topic + ": field '" + name + "' has the wrong type");
      f = bits_to_double(d->raw[0]);
    } else if constexpr (std::is_integral_v<F>) {
      if (d->raw.size() != 1) throw InputError("log channel " + topic + ": field '" + name + "' has the wrong type");
      f = static_cast<F>(d->number(0));
    } else {
      if constexpr (std::is_same_v<F, std::vector<double>>) f.resize(d->raw.size());
      if (d->type != recorder::FieldType::kFloat64 || d->raw.size() != f.size()) {
        throw InputError("log channel " + topic + ": field '" + name + "' has the wrong size");
      }
      for (std::size_t i = 0; i < f.size(); ++i) f[i] = bits_to_double(d->raw[i]);
    }
  });
}

/// Decodes a message written in this binary's own layout of T (the caller has checked that the
/// channel's schema text equals the one field_specs(T, visit) generates) straight from its
/// bytes, without the generic decoder: every field in visit order at its wire size, exactly as
/// encode() wrote it. Returns false (value unspecified) when `size` is not the layout's size.
/// std::vector fields are read with their current size.
template <class T, class Visit>
bool decode_own_layout(const std::uint8_t* data, std::size_t size, T& value, Visit visit) {
  std::size_t expected = 0;
  visit(value, [&](const char*, const char*, const auto& f) {
    using F = std::decay_t<decltype(f)>;
    if constexpr (std::is_arithmetic_v<F>) {
      expected += sizeof(F);
    } else {
      expected += sizeof(double) * f.size();
    }
  });
  if (expected != size) return false;
  std::size_t pos = 0;
  visit(value, [&](const char*, const char*, auto& f) {
    using F = std::decay_t<decltype(f)>;
    auto load = [&](auto* out, std::size_t n) {
      using E = std::remove_pointer_t<decltype(out)>;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
      if (n > 0) std::memcpy(out, data + pos, sizeof(E) * n);
      pos += sizeof(E) * n;
#else
      for (std::size_t i = 0; i < n; ++i) {
        std::uint64_t bits = 0;
        for (std::size_t b = 0; b < sizeof(E); ++b) bits |= static_cast<std::uint64_t>(data[pos + b]) << (8 * b);
        pos += sizeof(E);
        std::memcpy(&out[i], &bits, sizeof(E));
      }
#endif
    };
    if constexpr (std::is_arithmetic_v<F>) {
      load(&f, 1);
    } else {
      load(f.data(), f.size());
    }
  });
  return true;
}

// Visit adaptors for the structs of a walk log.
inline auto visit_sensors = [](auto& x, auto&& v) { visit_sensor_fields(x, v); };
inline auto visit_command = [](auto& x, auto&& v) { visit_command_fields(x, v); };
inline auto visit_telemetry = [](auto& x, auto&& v) { controller::visit_fields(x, v); };
inline auto visit_truth = [](auto& x, auto&& v) { visit_truth_fields(x, v); };
inline auto visit_event = [](auto& x, auto&& v) { controller::visit_fields_event(x, v); };

/// The five flat channel layouts of a walk log.
recorder::MessageSpec sensors_spec();
recorder::MessageSpec command_spec();
recorder::MessageSpec telemetry_spec();
recorder::MessageSpec truth_spec();
recorder::MessageSpec event_spec();

}  // namespace biped::app
