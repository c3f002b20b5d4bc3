// Message layouts: schema text generation and parsing, the encoder and the decoder, bit for bit.
#include "recorder/message.h"

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "sample_log.h"

namespace biped::recorder {
namespace {

using test::all_types_spec;
using test::special_doubles;
using test::to_bits;

TEST(MessageSpec, SchemaTextHasOneLinePerFieldWithUnits) {
  const std::string text = test::sensors_spec().schema_text();
  EXPECT_EQ(text,
            "uint64 tick\n"
            "float64 time_s  # unit: s\n"
            "float64[30] q_rad  # unit: rad\n"
            "float64[6] force_n  # unit: N\n");
}

TEST(MessageSpec, ParseIsTheInverseOfSchemaText) {
  const MessageSpec spec = all_types_spec();
  const std::vector<FieldSpec> parsed = parse_schema_text(spec.schema_text());
  ASSERT_EQ(parsed.size(), spec.fields.size());
  for (std::size_t i = 0; i < parsed.size(); ++i) {
    EXPECT_EQ(parsed[i].name, spec.fields[i].name);
    EXPECT_EQ(parsed[i].type, spec.fields[i].type);
    EXPECT_EQ(parsed[i].array_len, spec.fields[i].array_len);
    EXPECT_EQ(parsed[i].unit, spec.fields[i].unit);
  }
}

TEST(MessageSpec, ParseAcceptsCommentsAndBlankLines) {
  const auto f = parse_schema_text("# header comment\n\n  float64 x   # unit: m/s \nbool b\n");
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].unit, "m/s");
  EXPECT_EQ(f[1].type, FieldType::kBool);
}

TEST(MessageSpec, ParseRejectsWhatItDoesNotSupport) {
  EXPECT_THROW(parse_schema_text("float64[] x\n"), InputError);
  EXPECT_THROW(parse_schema_text("geometry_msgs/Pose p\n"), InputError);
  EXPECT_THROW(parse_schema_text("int32 X=3\n"), InputError);
  EXPECT_THROW(parse_schema_text("float32 x\n"), InputError);
  EXPECT_THROW(parse_schema_text("float64\n"), InputError);
  EXPECT_THROW(parse_schema_text("float64[99999999999] x\n"), InputError);
}

TEST(MessageSpec, ValidateNamesTheBadField) {
  MessageSpec s = all_types_spec();
  s.fields.push_back({"x_m", FieldType::kFloat64, 0, "m"});
  try {
    s.validate();
    FAIL() << "duplicate accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x_m"), std::string::npos) << e.what();
  }
  s = all_types_spec();
  s.fields[0].name = "9bad";
  EXPECT_THROW(s.validate(), InputError);
  s = all_types_spec();
  s.fields.push_back({"names", FieldType::kString, 3, ""});
  EXPECT_THROW(s.validate(), InputError);
}

TEST(MessageBuilder, RejectsFieldsOutOfOrderOrMissing) {
  MessageBuilder b(test::sensors_spec());
  EXPECT_THROW(b.begin().add_float64(1.0), std::logic_error);
  b.begin().add_uint64(1).add_float64(0.0);
  EXPECT_THROW(b.finish(), std::logic_error);
  std::array<double, 5> wrong{};
  EXPECT_THROW(b.begin().add_uint64(1).add_float64(0.0).add_float64_array(wrong),
               std::logic_error);
}

TEST(MessageBuilder, WireFormatIsFlatLittleEndianRos1) {
  MessageSpec s;
  s.topic = "/t";
  s.schema_name = "t/T";
  s.fields = {{"a", FieldType::kUint32, 0, ""}, {"s", FieldType::kString, 0, ""},
              {"b", FieldType::kBool, 0, ""}, {"v", FieldType::kFloat64, 2, ""}};
  MessageBuilder b(s);
  const double v[2] = {1.0, -2.0};
  const auto& bytes = b.begin().add_uint32(0x01020304).add_string("hi").add_bool(true)
                          .add_float64_array(v, 2).finish();
  const std::vector<std::uint8_t> expected = {
      0x04, 0x03, 0x02, 0x01,  // uint32
      2, 0, 0, 0, 'h', 'i',    // string: uint32 length + bytes
      1,                       // bool
      0, 0, 0, 0, 0, 0, 0xF0, 0x3F,  // 1.0
      0, 0, 0, 0, 0, 0, 0x00, 0xC0}; // -2.0 (fixed array: no length prefix)
  EXPECT_EQ(bytes, expected);
}

TEST(MessageBuilder, DoesNotReallocateOnceGrown) {
  MessageBuilder b(all_types_spec());
  test::build_all(b, 1);
  const std::uint8_t* data = b.finish().data();
  for (std::uint64_t k = 2; k < 50; ++k) {
    test::build_all(b, k % 2 ? 1 : 3);  // same string length as k = 1 or shorter
    (void)b.finish();
  }
  test::build_all(b, 1);
  EXPECT_EQ(b.finish().data(), data);
}

TEST(MessageDecoder, RoundTripsEveryTypeBitForBit) {
  const MessageSpec spec = all_types_spec();
  MessageBuilder b(spec);
  MessageDecoder d(spec.schema_text());
  const std::vector<double> sp = special_doubles();
  for (std::uint64_t k = 0; k < 3 * sp.size(); ++k) {
    test::build_all(b, k);
    const std::vector<std::uint8_t> bytes = b.finish();
    const DecodedMessage m = d.decode(bytes.data(), bytes.size());
    ASSERT_EQ(m.fields.size(), spec.fields.size());
    // Re-encode from the decoded values and compare bytes: every field bit for bit.
    MessageBuilder r(spec);
    r.begin();
    for (const DecodedField& f : m.fields) {
      switch (f.type) {
        case FieldType::kFloat64:
          if (f.array_len == 0) {
            r.add_float64(f.number());
          } else {
            std::vector<double> v;
            for (std::size_t i = 0; i < f.raw.size(); ++i) v.push_back(f.number(i));
            r.add_float64_array(v);
          }
          break;
        case FieldType::kUint64: r.add_uint64(f.raw[0]); break;
        case FieldType::kInt64: r.add_int64(static_cast<std::int64_t>(f.raw[0])); break;
        case FieldType::kInt32: r.add_int32(static_cast<std::int32_t>(f.raw[0])); break;
        case FieldType::kUint32: r.add_uint32(static_cast<std::uint32_t>(f.raw[0])); break;
        case FieldType::kUint8: r.add_uint8(static_cast<std::uint8_t>(f.raw[0])); break;
        case FieldType::kBool: r.add_bool(f.raw[0] != 0); break;
        case FieldType::kString: r.add_string(f.text); break;
      }
    }
    EXPECT_EQ(r.finish(), bytes) << "message " << k;
    // And the special doubles by their bits.
    const DecodedField* q = m.find("q_rad");
    ASSERT_NE(q, nullptr);
    for (std::size_t i = 0; i < 7; ++i) {
      EXPECT_EQ(q->raw[i], to_bits(sp[(k + i) % sp.size()]));
    }
  }
}

TEST(MessageDecoder, SignedValuesAreSignExtended) {
  MessageBuilder b(all_types_spec());
  test::build_all(b, 1);  // i64 = INT64_MIN + 1, i32 = INT32_MIN
  const std::vector<std::uint8_t> bytes = b.finish();
  const DecodedMessage m = MessageDecoder(all_types_spec().schema_text()).decode(bytes.data(), bytes.size());
  EXPECT_EQ(m.find("i64")->to_string(), "-9223372036854775807");
  EXPECT_EQ(m.find("i32")->to_string(), "-2147483648");
  EXPECT_EQ(m.find("u32")->to_string(), "4294967294");
  EXPECT_EQ(m.find("flag")->raw[0], 0u);
}

TEST(MessageDecoder, RejectsShortLongAndBadStrings) {
  MessageBuilder b(all_types_spec());
  test::build_all(b, 1);
  std::vector<std::uint8_t> bytes = b.finish();
  MessageDecoder d(all_types_spec().schema_text());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_THROW(d.decode(bytes.data(), n), InputError) << n;
  }
  bytes.push_back(0);
  EXPECT_THROW(d.decode(bytes.data(), bytes.size()), InputError);
}

TEST(FormatDouble, SeventeenDigitsRoundTrip) {
  for (double v : special_doubles()) {
    if (std::isnan(v)) {
      EXPECT_EQ(format_double(v), "nan");
      continue;
    }
    const std::string s = format_double(v);
    if (std::isinf(v)) continue;
    EXPECT_EQ(to_bits(std::strtod(s.c_str(), nullptr)), to_bits(v)) << s;
  }
}

}  // namespace
}  // namespace biped::recorder
