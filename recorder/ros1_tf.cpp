#include "recorder/ros1_tf.h"

#include <cstring>

#include "base/input_error.h"

namespace biped::recorder {
namespace {

class Cursor {
 public:
  Cursor(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint32_t u32() {
    const std::uint8_t* p = take(4);
    return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
           static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
  }
  double f64() {
    const std::uint8_t* p = take(8);
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(p[i]) << (8 * i);
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  std::string str() {
    const std::uint32_t n = u32();
    const std::uint8_t* p = take(n);
    return std::string(reinterpret_cast<const char*>(p), n);
  }
  std::size_t left() const { return size_ - pos_; }

 private:
  const std::uint8_t* take(std::size_t n) {
    if (n > size_ - pos_) {
      throw InputError("tf2_msgs/TFMessage: " + std::to_string(size_) + " bytes end at byte " +
                       std::to_string(pos_) + " inside a field of " + std::to_string(n) + " bytes");
    }
    const std::uint8_t* p = data_ + pos_;
    pos_ += n;
    return p;
  }
  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0;
};

}  // namespace

std::vector<TfTransform> decode_tf_message(const std::uint8_t* data, std::size_t size) {
  Cursor c(data, size);
  const std::uint32_t n = c.u32();
  // Each transform takes at least 4 + 8 + 4 + 4 + 56 bytes: a count beyond that is damage.
  if (n > c.left() / 76) {
    throw InputError("tf2_msgs/TFMessage: " + std::to_string(n) + " transforms cannot fit in " +
                     std::to_string(size) + " bytes");
  }
  std::vector<TfTransform> out(n);
  for (TfTransform& t : out) {
    c.u32();  // header.seq
    const std::uint64_t sec = c.u32();
    const std::uint64_t nsec = c.u32();
    t.stamp_ns = sec * 1'000'000'000ull + nsec;
    t.parent = c.str();
    t.child = c.str();
    for (double& v : t.translation_m) v = c.f64();
    for (double& v : t.rotation_xyzw) v = c.f64();
  }
  if (c.left() != 0) {
    throw InputError("tf2_msgs/TFMessage: " + std::to_string(c.left()) + " bytes left after " +
                     std::to_string(n) + " transforms");
  }
  return out;
}

}  // namespace biped::recorder
