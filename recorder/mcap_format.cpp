#include "recorder/mcap_format.h"

#include <array>
#include <cstring>

#include <zlib.h>

#include "base/input_error.h"

namespace biped::recorder::mcap {

const std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

std::uint32_t crc32_update(std::uint32_t crc, const void* data, std::size_t size) {
  // zlib's CRC-32 is MCAP's (the IEEE polynomial, reflected, initial and final XOR 0xFFFFFFFF)
  // and about twice as fast as a slicing-by-16 table: crc32_z continues a running CRC.
  return static_cast<std::uint32_t>(crc32_z(crc, static_cast<const Bytef*>(data), size));
}

void ByteWriter::le(std::uint64_t v, int n) {
  std::uint8_t b[8];
  for (int i = 0; i < n; ++i) b[i] = static_cast<std::uint8_t>(v >> (8 * i));
  out_->insert(out_->end(), b, b + n);
}

void ByteWriter::raw(const void* data, std::size_t size) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  out_->insert(out_->end(), p, p + size);
}

void ByteWriter::str(const std::string& s) {
  u32(static_cast<std::uint32_t>(s.size()));
  raw(s.data(), s.size());
}

void ByteWriter::str_map(const std::map<std::string, std::string>& m) {
  const std::size_t len_pos = out_->size();
  u32(0);
  for (const auto& [k, v] : m) {
    str(k);
    str(v);
  }
  const std::uint64_t len = out_->size() - len_pos - 4;
  for (int i = 0; i < 4; ++i) (*out_)[len_pos + i] = static_cast<std::uint8_t>(len >> (8 * i));
}

std::size_t ByteWriter::begin_record(Op op) {
  const std::size_t start = out_->size();
  u8(static_cast<std::uint8_t>(op));
  u64(0);
  return start;
}

void ByteWriter::end_record(std::size_t start) {
  const std::uint64_t len = out_->size() - start - kRecordPrefixSize;
  for (int i = 0; i < 8; ++i) (*out_)[start + 1 + i] = static_cast<std::uint8_t>(len >> (8 * i));
}

void ByteReader::need(std::uint64_t n) const {
  if (n > size_ - pos_) {
    throw InputError((context_ref_ ? *context_ref_ : context_) + ": field at byte " + std::to_string(pos_) + " needs " +
                     std::to_string(n) + " bytes, only " + std::to_string(size_ - pos_) +
                     " remain in the record");
  }
}

std::uint8_t ByteReader::u8() {
  need(1);
  return data_[pos_++];
}

#define BIPED_READ_LE(method, type, n)                                                \
  type ByteReader::method() {                                                         \
    need(n);                                                                          \
    std::uint64_t v = 0;                                                              \
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(data_[pos_ + i]) << (8 * i); \
    pos_ += n;                                                                        \
    return static_cast<type>(v);                                                      \
  }
BIPED_READ_LE(u16, std::uint16_t, 2)
BIPED_READ_LE(u32, std::uint32_t, 4)
BIPED_READ_LE(u64, std::uint64_t, 8)
#undef BIPED_READ_LE

const std::uint8_t* ByteReader::skip(std::uint64_t n) {
  need(n);
  const std::uint8_t* p = data_ + pos_;
  pos_ += n;
  return p;
}

std::string ByteReader::str() {
  const std::uint32_t n = u32();
  const std::uint8_t* p = skip(n);
  return std::string(reinterpret_cast<const char*>(p), n);
}

const std::uint8_t* ByteReader::bytes32(std::uint32_t* size) {
  *size = u32();
  return skip(*size);
}

const std::uint8_t* ByteReader::bytes64(std::uint64_t* size) {
  *size = u64();
  return skip(*size);
}

std::map<std::string, std::string> ByteReader::str_map() {
  std::uint32_t len = 0;
  const std::uint8_t* p = bytes32(&len);
  ByteReader sub(p, len, (context_ref_ ? *context_ref_ : context_) + " (map)");
  std::map<std::string, std::string> m;
  while (sub.remaining() > 0) {
    std::string k = sub.str();
    m[k] = sub.str();
  }
  return m;
}

}  // namespace biped::recorder::mcap
