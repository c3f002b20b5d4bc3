#include "recorder/message.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <sstream>
#include <stdexcept>

#include "base/input_error.h"

namespace biped::recorder {
namespace {

std::size_t wire_size(FieldType type) {
  switch (type) {
    case FieldType::kFloat64:
    case FieldType::kUint64:
    case FieldType::kInt64:
      return 8;
    case FieldType::kInt32:
    case FieldType::kUint32:
      return 4;
    case FieldType::kUint8:
    case FieldType::kBool:
      return 1;
    case FieldType::kString:
      return 0;
  }
  return 0;
}

bool valid_name(const std::string& name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

bool parse_type(const std::string& text, FieldType* type) {
  static const std::pair<const char*, FieldType> kTypes[] = {
      {"float64", FieldType::kFloat64}, {"uint64", FieldType::kUint64},
      {"int64", FieldType::kInt64},     {"int32", FieldType::kInt32},
      {"uint32", FieldType::kUint32},   {"uint8", FieldType::kUint8},
      {"bool", FieldType::kBool},       {"string", FieldType::kString}};
  for (const auto& [name, value] : kTypes) {
    if (text == name) {
      *type = value;
      return true;
    }
  }
  return false;
}

std::string trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::uint64_t load_le(const std::uint8_t* p, std::size_t n) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return v;
}

}  // namespace

const char* field_type_name(FieldType type) {
  switch (type) {
    case FieldType::kFloat64: return "float64";
    case FieldType::kUint64: return "uint64";
    case FieldType::kInt64: return "int64";
    case FieldType::kInt32: return "int32";
    case FieldType::kUint32: return "uint32";
    case FieldType::kUint8: return "uint8";
    case FieldType::kBool: return "bool";
    case FieldType::kString: return "string";
  }
  return "?";
}

void MessageSpec::validate() const {
  if (topic.empty()) throw InputError("message spec: topic is empty (expected e.g. \"/sensors\")");
  if (schema_name.empty()) {
    throw InputError("message spec " + topic + ": schema_name is empty (expected e.g. \"biped/X\")");
  }
  std::set<std::string> seen;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const FieldSpec& f = fields[i];
    const std::string where = "message spec " + topic + ": fields[" + std::to_string(i) + "] \"" +
                              f.name + "\"";
    if (!valid_name(f.name)) {
      throw InputError(where + ": invalid name (expected [A-Za-z][A-Za-z0-9_]*)");
    }
    if (!seen.insert(f.name).second) throw InputError(where + ": duplicate field name");
    if (f.type == FieldType::kString && f.array_len != 0) {
      throw InputError(where + ": string arrays are not supported (array_len must be 0)");
    }
    if (f.unit.find('\n') != std::string::npos) {
      throw InputError(where + ": unit contains a newline");
    }
  }
}

std::string MessageSpec::schema_text() const {
  std::string out;
  for (const FieldSpec& f : fields) {
    out += field_type_name(f.type);
    if (f.array_len > 0) out += "[" + std::to_string(f.array_len) + "]";
    out += " " + f.name;
    if (!f.unit.empty()) out += "  # unit: " + f.unit;
    out += "\n";
  }
  return out;
}

std::vector<FieldSpec> parse_schema_text(const std::string& text) {
  std::vector<FieldSpec> fields;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::string comment;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) {
      comment = trim(line.substr(hash + 1));
      line = line.substr(0, hash);
    }
    line = trim(line);
    if (line.empty()) continue;
    if (line.rfind("MSG:", 0) == 0 || line.rfind("====", 0) == 0) {
      throw InputError("schema line " + std::to_string(line_no) + ": nested message definitions " +
                       "are not supported");
    }
    const auto bad = [&](const std::string& why) {
      return InputError("schema line " + std::to_string(line_no) + " \"" + line + "\": " + why);
    };
    std::istringstream words(line);
    std::string type_text, name, rest;
    words >> type_text >> name;
    if (name.empty()) throw bad("expected \"type name\"");
    if (words >> rest) throw bad("unexpected text after the field name (constants unsupported)");
    if (name.find('=') != std::string::npos) throw bad("constants are not supported");
    FieldSpec f;
    f.name = name;
    const std::size_t br = type_text.find('[');
    std::string base = type_text;
    if (br != std::string::npos) {
      if (type_text.back() != ']') throw bad("malformed array type");
      const std::string len = type_text.substr(br + 1, type_text.size() - br - 2);
      base = type_text.substr(0, br);
      if (len.empty()) throw bad("variable-length arrays are not supported");
      if (len.size() > 9 || len.find_first_not_of("0123456789") != std::string::npos) {
        throw bad("array length must be a positive integer below 1e9");
      }
      f.array_len = std::stoul(len);
      if (f.array_len == 0) throw bad("zero-length arrays are not supported");
    }
    if (!parse_type(base, &f.type)) {
      throw bad("unsupported type \"" + base +
                "\" (expected float64, uint64, int64, int32, uint32, uint8, bool, string)");
    }
    if (f.type == FieldType::kString && f.array_len != 0) throw bad("string arrays unsupported");
    if (!valid_name(f.name)) throw bad("invalid field name");
    if (comment.rfind("unit:", 0) == 0) f.unit = trim(comment.substr(5));
    fields.push_back(std::move(f));
  }
  return fields;
}

// ---------------------------------------------------------------------------------------------

MessageBuilder::MessageBuilder(const MessageSpec& spec) : spec_(spec) { spec_.validate(); }

MessageBuilder& MessageBuilder::begin() {
  used_ = 0;
  field_ = 0;
  return *this;
}

const FieldSpec& MessageBuilder::next(FieldType type, bool array) {
  if (field_ >= spec_.fields.size()) {
    throw std::logic_error("MessageBuilder " + spec_.topic + ": more fields written than the " +
                           std::to_string(spec_.fields.size()) + " of the spec");
  }
  const FieldSpec& f = spec_.fields[field_];
  if (f.type != type || (f.array_len != 0) != array) {
    throw std::logic_error("MessageBuilder " + spec_.topic + ": field \"" + f.name + "\" is " +
                           field_type_name(f.type) +
                           (f.array_len ? "[" + std::to_string(f.array_len) + "]" : "") +
                           ", written as " + field_type_name(type) + (array ? "[]" : ""));
  }
  ++field_;
  return f;
}

void MessageBuilder::reserve_more(std::size_t size) {
  if (used_ + size > buffer_.size()) buffer_.resize(std::max(used_ + size, 2 * buffer_.size()));
}

void MessageBuilder::put(const void* data, std::size_t size) {
  reserve_more(size);
  if (size > 0) std::memcpy(buffer_.data() + used_, data, size);
  used_ += size;
}

namespace {
template <class T>
void to_le(T value, std::uint8_t* out) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T); ++i) out[i] = static_cast<std::uint8_t>(bits >> (8 * i));
}
}  // namespace

#define BIPED_ADD_SCALAR(method, ctype, ftype)          \
  MessageBuilder& MessageBuilder::method(ctype value) { \
    next(ftype, false);                                  \
    std::uint8_t b[sizeof(ctype)];                       \
    to_le<ctype>(value, b);                              \
    put(b, sizeof(ctype));                               \
    return *this;                                        \
  }
BIPED_ADD_SCALAR(add_float64, double, FieldType::kFloat64)
BIPED_ADD_SCALAR(add_uint64, std::uint64_t, FieldType::kUint64)
BIPED_ADD_SCALAR(add_int64, std::int64_t, FieldType::kInt64)
BIPED_ADD_SCALAR(add_int32, std::int32_t, FieldType::kInt32)
BIPED_ADD_SCALAR(add_uint32, std::uint32_t, FieldType::kUint32)
BIPED_ADD_SCALAR(add_uint8, std::uint8_t, FieldType::kUint8)
#undef BIPED_ADD_SCALAR

MessageBuilder& MessageBuilder::add_bool(bool value) {
  next(FieldType::kBool, false);
  const std::uint8_t b = value ? 1 : 0;
  put(&b, 1);
  return *this;
}

MessageBuilder& MessageBuilder::add_string(const std::string& value) {
  next(FieldType::kString, false);
  if (value.size() > 0xFFFFFFFFull) throw std::logic_error("MessageBuilder: string too long");
  std::uint8_t b[4];
  to_le<std::uint32_t>(static_cast<std::uint32_t>(value.size()), b);
  put(b, 4);
  put(value.data(), value.size());
  return *this;
}

MessageBuilder& MessageBuilder::add_float64_array(const double* values, std::size_t count) {
  const FieldSpec& f = next(FieldType::kFloat64, true);
  if (count != f.array_len) {
    throw std::logic_error("MessageBuilder " + spec_.topic + ": field \"" + f.name + "\" has " +
                           std::to_string(f.array_len) + " elements, given " +
                           std::to_string(count));
  }
  reserve_more(8 * count);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  // The host's doubles are already the little-endian wire format: one copy.
  if (count > 0) std::memcpy(buffer_.data() + used_, values, 8 * count);
  used_ += 8 * count;
#else
  for (std::size_t i = 0; i < count; ++i) {
    to_le<double>(values[i], buffer_.data() + used_);
    used_ += 8;
  }
#endif
  return *this;
}

const std::vector<std::uint8_t>& MessageBuilder::finish() {
  if (field_ != spec_.fields.size()) {
    throw std::logic_error("MessageBuilder " + spec_.topic + ": only " + std::to_string(field_) +
                           " of " + std::to_string(spec_.fields.size()) + " fields written");
  }
  buffer_.resize(used_);  // shrinking keeps the capacity
  return buffer_;
}

// ---------------------------------------------------------------------------------------------

double DecodedField::number(std::size_t i) const {
  if (type == FieldType::kString || i >= raw.size()) return std::nan("");
  const std::uint64_t r = raw[i];
  switch (type) {
    case FieldType::kFloat64: {
      double d;
      std::memcpy(&d, &r, 8);
      return d;
    }
    case FieldType::kInt64:
    case FieldType::kInt32:
      return static_cast<double>(static_cast<std::int64_t>(r));
    default:
      return static_cast<double>(r);
  }
}

std::string DecodedField::to_string(std::size_t i) const {
  if (type == FieldType::kString) return text;
  if (i >= raw.size()) return "";
  switch (type) {
    case FieldType::kFloat64: return format_double(number(i));
    case FieldType::kInt64:
    case FieldType::kInt32: return std::to_string(static_cast<std::int64_t>(raw[i]));
    default: return std::to_string(raw[i]);
  }
}

const DecodedField* DecodedMessage::find(const std::string& name) const {
  for (const DecodedField& f : fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::string format_double(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", value);
  return buf;
}

MessageDecoder::MessageDecoder(const std::string& schema_text)
    : fields_(parse_schema_text(schema_text)) {}

DecodedMessage MessageDecoder::decode(const std::uint8_t* data, std::size_t size) const {
  DecodedMessage msg;
  msg.fields.reserve(fields_.size());
  std::size_t pos = 0;
  const auto need = [&](std::size_t n, const FieldSpec& f) {
    if (n > size - pos) {
      throw InputError("message of " + std::to_string(size) + " bytes ends inside field \"" +
                       f.name + "\" at byte " + std::to_string(pos));
    }
  };
  for (const FieldSpec& f : fields_) {
    DecodedField out;
    out.name = f.name;
    out.type = f.type;
    out.array_len = f.array_len;
    out.unit = f.unit;
    if (f.type == FieldType::kString) {
      need(4, f);
      const std::uint64_t len = load_le(data + pos, 4);
      pos += 4;
      need(len, f);
      out.text.assign(reinterpret_cast<const char*>(data + pos), len);
      pos += len;
    } else {
      const std::size_t n = f.array_len == 0 ? 1 : f.array_len;
      const std::size_t w = wire_size(f.type);
      if (n > (size - pos) / w) need(n * w + 1, f);  // throws; avoids overflow in n * w
      out.raw.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        std::uint64_t v = load_le(data + pos, w);
        if (f.type == FieldType::kInt32) {
          v = static_cast<std::uint64_t>(static_cast<std::int64_t>(static_cast<std::int32_t>(
              static_cast<std::uint32_t>(v))));
        }
        out.raw[i] = v;
        pos += w;
      }
    }
    msg.fields.push_back(std::move(out));
  }
  if (pos != size) {
    throw InputError("message has " + std::to_string(size - pos) +
                     " bytes left over after the last field (schema mismatch)");
  }
  return msg;
}

}  // namespace biped::recorder
