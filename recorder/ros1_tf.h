// Reading tf2_msgs/TFMessage in the ROS 1 serialization: the layout of a walk log's /tf and
// /tf_static, decoded into plain transforms (the plots rebuild link poses from them). Only the
// recorder's byte layouts: no Eigen, no chaining.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace biped::recorder {

/// The schema name of /tf and /tf_static channels.
inline constexpr const char* kTfMessageSchema = "tf2_msgs/TFMessage";

/// One geometry_msgs/TransformStamped: the pose of `child` in `parent`.
struct TfTransform {
  std::string parent;  ///< header.frame_id
  std::string child;   ///< child_frame_id
  std::uint64_t stamp_ns = 0;
  std::array<double, 3> translation_m{};
  std::array<double, 4> rotation_xyzw{0.0, 0.0, 0.0, 1.0};
};

/// Decodes one tf2_msgs/TFMessage (every transform, in message order). Throws biped::InputError
/// when the bytes end early or are left over.
std::vector<TfTransform> decode_tf_message(const std::uint8_t* data, std::size_t size);

}  // namespace biped::recorder
