// Message layouts for the recorder: a flat list of typed, unit-annotated fields, the ros1msg
// schema text generated from it, a reusable encoder to the ros1 wire format and a decoder
// that turns bytes plus schema text back into named values. The recorder knows layouts, not
// controllers: whoever records a signal describes it with a MessageSpec.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace biped::recorder {

/// Primitive types of a field; names and wire sizes follow ROS 1 (little-endian, bool = 1 byte,
/// string = uint32 byte length + bytes).
enum class FieldType { kFloat64, kUint64, kInt64, kInt32, kUint32, kUint8, kBool, kString };

/// The ros1msg type name of `type` ("float64", "uint64", ..., "string").
const char* field_type_name(FieldType type);

/// One field of a message.
struct FieldSpec {
  std::string name;                       ///< field name, [A-Za-z][A-Za-z0-9_]*
  FieldType type = FieldType::kFloat64;   ///< element type
  std::size_t array_len = 0;              ///< 0 = scalar, N = fixed-size array type[N] (not string)
  std::string unit;                       ///< physical unit text ("m", "rad", "N"); may be empty
};

/// The layout of all messages on one topic.
struct MessageSpec {
  std::string topic;        ///< channel topic, e.g. "/sensors"
  std::string schema_name;  ///< schema name, e.g. "biped/SensorFrame"
  std::vector<FieldSpec> fields;

  /// Throws biped::InputError naming the bad field (empty or duplicate name, invalid characters,
  /// string arrays, empty topic or schema name).
  void validate() const;
  /// The ros1msg schema text: one line per field, e.g. `float64[30] q_rad  # unit: rad`.
  std::string schema_text() const;
};

/// Parses the ros1msg subset that MessageSpec::schema_text() generates (primitive scalars and
/// fixed-size arrays, `# unit: X` comments, blank and comment lines) into fields. Throws
/// biped::InputError naming the line for anything else (variable arrays, nested types, constants).
std::vector<FieldSpec> parse_schema_text(const std::string& text);

/// Encodes one message at a time into a reusable byte buffer (no allocation once it has grown).
/// Fields must be written in spec order with the matching type; a mismatch is a programming
/// error and throws std::logic_error naming the field.
class MessageBuilder {
 public:
  explicit MessageBuilder(const MessageSpec& spec);

  /// Starts a new message (keeps the buffer's capacity).
  MessageBuilder& begin();
  MessageBuilder& add_float64(double value);
  MessageBuilder& add_uint64(std::uint64_t value);
  MessageBuilder& add_int64(std::int64_t value);
  MessageBuilder& add_int32(std::int32_t value);
  MessageBuilder& add_uint32(std::uint32_t value);
  MessageBuilder& add_uint8(std::uint8_t value);
  MessageBuilder& add_bool(bool value);
  MessageBuilder& add_string(const std::string& value);
  /// A fixed-size float64 array field; `count` must equal the field's array_len.
  MessageBuilder& add_float64_array(const double* values, std::size_t count);
  /// Convenience for std::array / std::vector of doubles.
  template <class Container>
  MessageBuilder& add_float64_array(const Container& values) {
    return add_float64_array(values.data(), values.size());
  }
  /// Checks that every field was written; returns the encoded bytes (valid until begin()).
  const std::vector<std::uint8_t>& finish();

  const MessageSpec& spec() const { return spec_; }

 private:
  const FieldSpec& next(FieldType type, bool array);
  void put(const void* data, std::size_t size);
  /// Grows the buffer so that `size` more bytes fit after used_.
  void reserve_more(std::size_t size);

  MessageSpec spec_;
  std::vector<std::uint8_t> buffer_;
  std::size_t used_ = 0;
  std::size_t field_ = 0;
};

/// One decoded field. Numbers are kept exactly: `raw` holds, per element, the bits of a float64,
/// the value of an unsigned type, or the sign-extended two's complement of a signed type
/// (bool/uint8 as 0..255).
struct DecodedField {
  std::string name;
  FieldType type = FieldType::kFloat64;
  std::size_t array_len = 0;  ///< 0 = scalar (raw has one element)
  std::string unit;
  std::vector<std::uint64_t> raw;  ///< empty for strings
  std::string text;                ///< string fields only

  /// Element `i` as a double (exact for float64; integer types converted).
  double number(std::size_t i = 0) const;
  /// Element `i` as text: doubles with 17 significant digits ("nan", "inf", "-inf"), integers
  /// in decimal, strings as they are.
  std::string to_string(std::size_t i = 0) const;
  /// Number of elements (1 for scalars and strings).
  std::size_t size() const { return type == FieldType::kString ? 1 : raw.size(); }
};

/// A decoded message: fields in schema order.
struct DecodedMessage {
  std::vector<DecodedField> fields;
  /// The field called `name`, or nullptr.
  const DecodedField* find(const std::string& name) const;
};

/// Decodes ros1 messages of one schema.
class MessageDecoder {
 public:
  /// Parses `schema_text` (see parse_schema_text); throws biped::InputError if unsupported.
  explicit MessageDecoder(const std::string& schema_text);
  /// Decodes one message; throws biped::InputError when the bytes are too short, a string runs
  /// past the end, or bytes are left over.
  DecodedMessage decode(const std::uint8_t* data, std::size_t size) const;
  const std::vector<FieldSpec>& fields() const { return fields_; }

 private:
  std::vector<FieldSpec> fields_;
};

/// Formats a double with 17 significant digits ("nan", "inf", "-inf" for non-finite values).
std::string format_double(double value);

}  // namespace biped::recorder
