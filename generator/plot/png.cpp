#include "plot/png.hpp"

#include <array>
#include <cstdlib>
#include <stdexcept>

namespace kinegen::plot {

namespace {

class BitWriter {
 public:
  explicit BitWriter(std::string& out) : out_(out) {}
  // `count` bits of `value`, least significant first (deflate's order for everything but codes).
  void bits(uint32_t value, int count) {
    acc_ |= static_cast<uint64_t>(value) << n_;
    n_ += count;
    while (n_ >= 8) {
      out_.push_back(static_cast<char>(acc_ & 0xff));
      acc_ >>= 8;
      n_ -= 8;
    }
  }
  // A Huffman code: most significant bit first.
  void code(uint32_t code, int length) {
    uint32_t r = 0;
    for (int i = 0; i < length; ++i) r |= ((code >> i) & 1u) << (length - 1 - i);
    bits(r, length);
  }
  void flush() {
    if (n_ > 0) out_.push_back(static_cast<char>(acc_ & 0xff));
    acc_ = 0;
    n_ = 0;
  }

 private:
  std::string& out_;
  uint64_t acc_ = 0;
  int n_ = 0;
};

void literal(BitWriter& w, int v) {  // fixed code for literal/length symbol v (0..287)
  if (v < 144)
    w.code(0x30 + v, 8);
  else if (v < 256)
    w.code(0x190 + (v - 144), 9);
  else if (v < 280)
    w.code(v - 256, 7);
  else
    w.code(0xc0 + (v - 280), 8);
}

constexpr std::array<int, 29> kLenBase{3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                       15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                       67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::array<int, 29> kLenExtra{0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                        2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr std::array<int, 30> kDistBase{
    1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
    193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr std::array<int, 30> kDistExtra{0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                         6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

void match(BitWriter& w, int length, int distance) {
  int li = 28;
  while (kLenBase[li] > length) --li;
  literal(w, 257 + li);
  if (kLenExtra[li]) w.bits(length - kLenBase[li], kLenExtra[li]);
  int di = 29;
  while (kDistBase[di] > distance) --di;
  w.code(di, 5);
  if (kDistExtra[di]) w.bits(distance - kDistBase[di], kDistExtra[di]);
}

uint32_t adler32(const std::string& s) {
  uint32_t a = 1, b = 0;
  for (unsigned char c : s) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  return (b << 16) | a;
}

uint32_t crc32(const std::string& s) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  uint32_t c = 0xffffffffu;
  for (unsigned char ch : s) c = table[(c ^ ch) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

void put32(std::string& out, uint32_t v) {
  for (int k = 3; k >= 0; --k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

void chunk(std::string& out, const char* type, const std::string& data) {
  put32(out, static_cast<uint32_t>(data.size()));
  std::string body = std::string(type, 4) + data;
  out += body;
  put32(out, crc32(body));
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

}  // namespace

std::string zlib_compress(const std::string& in) {
  std::string out;
  out.push_back(static_cast<char>(0x78));
  out.push_back(static_cast<char>(0x01));
  BitWriter w(out);
  w.bits(1, 1);  // final block
  w.bits(1, 2);  // fixed Huffman codes
  constexpr int kWindow = 32768, kHashBits = 15, kMaxChain = 48, kMaxLen = 258;
  std::vector<int> head(1 << kHashBits, -1), prev(in.size(), -1);
  auto hash = [&](size_t i) {
    const auto* p = reinterpret_cast<const unsigned char*>(in.data()) + i;
    return ((p[0] << 10) ^ (p[1] << 5) ^ p[2]) & ((1 << kHashBits) - 1);
  };
  auto insert = [&](size_t i) {
    if (i + 2 >= in.size()) return;
    const int h = hash(i);
    prev[i] = head[h];
    head[h] = static_cast<int>(i);
  };
  size_t i = 0;
  while (i < in.size()) {
    int best_len = 0, best_dist = 0;
    if (i + 2 < in.size()) {
      int cand = head[hash(i)];
      const int limit = static_cast<int>(std::min<size_t>(kMaxLen, in.size() - i));
      for (int chain = 0; cand >= 0 && chain < kMaxChain; ++chain, cand = prev[cand]) {
        const int dist = static_cast<int>(i) - cand;
        if (dist > kWindow) break;
        int len = 0;
        while (len < limit && in[cand + len] == in[i + len]) ++len;
        if (len > best_len) {
          best_len = len;
          best_dist = dist;
          if (len == limit) break;
        }
      }
    }
    if (best_len >= 3) {
      match(w, best_len, best_dist);
      for (int k = 0; k < best_len; ++k) insert(i + k);
      i += best_len;
    } else {
      literal(w, static_cast<unsigned char>(in[i]));
      insert(i);
      ++i;
    }
  }
  literal(w, 256);  // end of block
  w.flush();
  put32(out, adler32(in));
  return out;
}

std::string encode_png_rgb(int width, int height, const std::vector<uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<size_t>(width) * height * 3)
    throw std::invalid_argument("encode_png_rgb: image size does not match the pixel data");
  const size_t stride = static_cast<size_t>(width) * 3;
  std::string raw;
  raw.reserve((stride + 1) * height);
  std::vector<uint8_t> zero(stride, 0), cand(stride), best(stride);
  for (int y = 0; y < height; ++y) {
    const uint8_t* row = rgb.data() + y * stride;
    const uint8_t* up = y > 0 ? row - stride : zero.data();
    long best_sum = -1;
    int best_type = 0;
    for (int type = 0; type < 5; ++type) {
      long sum = 0;
      for (size_t x = 0; x < stride; ++x) {
        const int a = x >= 3 ? row[x - 3] : 0, b = up[x], c = x >= 3 ? up[x - 3] : 0;
        int pred = 0;
        switch (type) {
          case 1:
            pred = a;
            break;
          case 2:
            pred = b;
            break;
          case 3:
            pred = (a + b) / 2;
            break;
          case 4:
            pred = paeth(a, b, c);
            break;
          default:
            break;
        }
        cand[x] = static_cast<uint8_t>(row[x] - pred);
        sum += cand[x] < 128 ? cand[x] : 256 - cand[x];
      }
      if (best_sum < 0 || sum < best_sum) {
        best_sum = sum;
        best_type = type;
        best = cand;
      }
    }
    raw.push_back(static_cast<char>(best_type));
    raw.append(reinterpret_cast<const char*>(best.data()), stride);
  }
  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  put32(ihdr, static_cast<uint32_t>(width));
  put32(ihdr, static_cast<uint32_t>(height));
  ihdr +=
      std::string("\x08\x02\x00\x00\x00", 5);  // 8 bit, RGB, deflate, adaptive filter, no interlace
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", zlib_compress(raw));
  chunk(png, "IEND", "");
  return png;
}

std::string base64(const std::string& s) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((s.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < s.size(); i += 3) {
    const uint32_t v = (static_cast<unsigned char>(s[i]) << 16) |
                       (static_cast<unsigned char>(s[i + 1]) << 8) |
                       static_cast<unsigned char>(s[i + 2]);
    out += k[v >> 18];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += k[v & 63];
  }
  if (i + 1 == s.size()) {
    const uint32_t v = static_cast<unsigned char>(s[i]) << 16;
    out += k[v >> 18];
    out += k[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == s.size()) {
    const uint32_t v =
        (static_cast<unsigned char>(s[i]) << 16) | (static_cast<unsigned char>(s[i + 1]) << 8);
    out += k[v >> 18];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

}  // namespace kinegen::plot
