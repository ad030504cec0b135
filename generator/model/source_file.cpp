#include "model/source_file.hpp"

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace dyngen::model {

namespace {

// ---------------------------------------------------------------------------------------------
// SHA-256 (FIPS 180-4), for the banner of the generated files; small enough not to justify a
// crypto dependency.

class Sha256 {
 public:
  void update(const std::string& bytes) {
    for (const char c : bytes) {
      block_[block_size_++] = static_cast<std::uint8_t>(c);
      if (block_size_ == block_.size()) {
        compress();
        block_size_ = 0;
      }
    }
    length_bits_ += static_cast<std::uint64_t>(bytes.size()) * 8;
  }

  std::string hex_digest() {
    const std::uint64_t length_bits = length_bits_;
    block_[block_size_++] = 0x80;
    if (block_size_ > 56) {
      std::fill(block_.begin() + block_size_, block_.end(), 0);
      compress();
      block_size_ = 0;
    }
    std::fill(block_.begin() + block_size_, block_.begin() + 56, 0);
    for (int i = 0; i < 8; ++i)
      block_[56 + i] = static_cast<std::uint8_t>(length_bits >> (56 - 8 * i));
    compress();
    static const char* const kHexDigits = "0123456789abcdef";
    std::string out;
    for (const std::uint32_t word : state_)
      for (int shift = 28; shift >= 0; shift -= 4) out += kHexDigits[(word >> shift) & 0xf];
    return out;
  }

 private:
  static std::uint32_t rotate_right(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

  void compress() {
    static constexpr std::array<std::uint32_t, 64> kRoundConstants = {
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
        0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
        0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
        0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
        0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
        0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
        0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
        0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
        0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
        0xc67178f2};
    std::array<std::uint32_t, 64> w{};
    for (int i = 0; i < 16; ++i)
      w[i] = (std::uint32_t{block_[4 * i]} << 24) | (std::uint32_t{block_[4 * i + 1]} << 16) |
             (std::uint32_t{block_[4 * i + 2]} << 8) | std::uint32_t{block_[4 * i + 3]};
    for (int i = 16; i < 64; ++i) {
      const std::uint32_t s0 =
          rotate_right(w[i - 15], 7) ^ rotate_right(w[i - 15], 18) ^ (w[i - 15] >> 3);
      const std::uint32_t s1 =
          rotate_right(w[i - 2], 17) ^ rotate_right(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    std::uint32_t a = state_[0], b = state_[1], c = state_[2], d = state_[3];
    std::uint32_t e = state_[4], f = state_[5], g = state_[6], h = state_[7];
    for (int i = 0; i < 64; ++i) {
      const std::uint32_t s1 = rotate_right(e, 6) ^ rotate_right(e, 11) ^ rotate_right(e, 25);
      const std::uint32_t choose = (e & f) ^ (~e & g);
      const std::uint32_t t1 = h + s1 + choose + kRoundConstants[i] + w[i];
      const std::uint32_t s0 = rotate_right(a, 2) ^ rotate_right(a, 13) ^ rotate_right(a, 22);
      const std::uint32_t majority = (a & b) ^ (a & c) ^ (b & c);
      const std::uint32_t t2 = s0 + majority;
      h = g;
      g = f;
      f = e;
      e = d + t1;
      d = c;
      c = b;
      b = a;
      a = t1 + t2;
    }
    state_[0] += a;
    state_[1] += b;
    state_[2] += c;
    state_[3] += d;
    state_[4] += e;
    state_[5] += f;
    state_[6] += g;
    state_[7] += h;
  }

  std::array<std::uint32_t, 8> state_ = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                         0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::array<std::uint8_t, 64> block_{};
  std::size_t block_size_ = 0;
  std::uint64_t length_bits_ = 0;
};

}  // namespace

std::string sha256_hex(const std::string& bytes) {
  Sha256 hash;
  hash.update(bytes);
  return hash.hex_digest();
}

namespace {

// ---------------------------------------------------------------------------------------------
// Text checks, before YAML sees the bytes: yaml-cpp would otherwise report a binary file as an
// obscure syntax error somewhere in the middle.

/// The byte length of the valid UTF-8 sequence starting at `pos`, or 0 if it is not valid
/// (overlong forms, surrogates and code points above U+10FFFF are invalid).
std::size_t utf8_sequence_length(const std::string& text, std::size_t pos) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(pos);
  if (lead < 0x80) return 1;
  std::size_t length;
  unsigned char min_second = 0x80, max_second = 0xbf;
  if (lead >= 0xc2 && lead <= 0xdf) {
    length = 2;
  } else if (lead >= 0xe0 && lead <= 0xef) {
    length = 3;
    if (lead == 0xe0) min_second = 0xa0;  // overlong
    if (lead == 0xed) max_second = 0x9f;  // UTF-16 surrogates
  } else if (lead >= 0xf0 && lead <= 0xf4) {
    length = 4;
    if (lead == 0xf0) min_second = 0x90;  // overlong
    if (lead == 0xf4) max_second = 0x8f;  // above U+10FFFF
  } else {
    return 0;
  }
  if (pos + length > text.size()) return 0;
  if (byte(pos + 1) < min_second || byte(pos + 1) > max_second) return 0;
  for (std::size_t i = 2; i < length; ++i)
    if (byte(pos + i) < 0x80 || byte(pos + i) > 0xbf) return 0;
  return length;
}

}  // namespace

void check_is_text(const std::string& bytes, const std::string& file, const std::string& kind) {
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t pos = 0; pos < bytes.size();) {
    const auto where = [&] {
      return SourceLocation{file, line, static_cast<int>(pos - line_start) + 1};
    };
    if (bytes[pos] == '\0')
      throw InputError(where(), "",
                       "not a text file: found a NUL byte (expected UTF-8 " + kind + ")");
    const std::size_t length = utf8_sequence_length(bytes, pos);
    if (length == 0) {
      std::ostringstream message;
      message << "not a text file: invalid UTF-8 byte 0x" << std::hex
              << static_cast<int>(static_cast<unsigned char>(bytes[pos])) << " (expected UTF-8 "
              << kind << ")";
      throw InputError(where(), "", message.str());
    }
    if (bytes[pos] == '\n') {
      ++line;
      line_start = pos + 1;
    }
    pos += length;
  }
}

std::string read_source_file(const std::string& path, const std::string& role) {
  const SourceLocation whole_file{path, 0, 0};
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw InputError(whole_file, "", "cannot read the " + role + ": it is a directory");
  const auto reason = [] { return std::string(errno ? std::strerror(errno) : "unknown error"); };
  errno = 0;
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw InputError(whole_file, "", "cannot open the " + role + ": " + reason());
  // Read at most one byte past the limit, so that /dev/zero or a huge file is refused quickly.
  std::string bytes(kMaxSourceBytes + 1, '\0');
  stream.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (stream.bad()) throw InputError(whole_file, "", "cannot read the " + role + ": " + reason());
  bytes.resize(static_cast<std::size_t>(stream.gcount()));
  if (bytes.size() > kMaxSourceBytes)
    throw InputError(whole_file, "",
                     "the " + role + " is larger than " + std::to_string(kMaxSourceBytes >> 20) +
                         " MiB (dyngen's input limit; a robot description is a few kB)");
  return bytes;
}

}  // namespace dyngen::model
