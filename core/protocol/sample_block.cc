#include "core/protocol/sample_block.h"

#include <zstd.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <memory>
#include <optional>

namespace hopsweep::protocol {
namespace {

constexpr std::uint32_t kMagic = 0x31425348;  // "HSB1"
constexpr std::size_t kHeaderBytes = 20;
// Statuses and roles are stored as these numbers: never renumber, only append.
static_assert(static_cast<int>(model::SampleStatus::kOk) == 0 &&
              static_cast<int>(model::SampleStatus::kNoPeriodicGait) == 1 &&
              static_cast<int>(model::SampleStatus::kFalls) == 2 &&
              static_cast<int>(model::SampleStatus::kMotorSaturates) == 3 &&
              static_cast<int>(model::SampleStatus::kIntegratorFailed) == 4);
constexpr std::uint8_t kLastStatus = static_cast<std::uint8_t>(model::SampleStatus::kIntegratorFailed);
constexpr std::uint8_t kLastRole = static_cast<std::uint8_t>(SampleRole::kOptimum);

static_assert(std::endian::native == std::endian::little, "blocks are little-endian on every supported machine");

template <typename T>
void Put(std::uint8_t*& at, T value) {
  std::memcpy(at, &value, sizeof value);
  at += sizeof value;
}

template <typename T>
T Get(const std::uint8_t*& at) {
  T value;
  std::memcpy(&value, at, sizeof value);
  at += sizeof value;
  return value;
}

// Writes `n` unsigned words (delta-coded already) as sizeof(Word) byte planes.
template <typename Word>
void PutPlanes(std::uint8_t*& at, std::size_t n, const Word* words) {
  for (std::size_t p = 0; p < sizeof(Word); ++p) {
    for (std::size_t i = 0; i < n; ++i) at[p * n + i] = static_cast<std::uint8_t>(words[i] >> (8 * p));
  }
  at += n * sizeof(Word);
}

template <typename Word>
void GetPlanes(const std::uint8_t*& at, std::size_t n, Word* words) {
  for (std::size_t i = 0; i < n; ++i) words[i] = at[i];
  for (std::size_t p = 1; p < sizeof(Word); ++p) {
    for (std::size_t i = 0; i < n; ++i) words[i] |= static_cast<Word>(at[p * n + i]) << (8 * p);
  }
  at += n * sizeof(Word);
}

std::size_t FixedBytes(std::size_t n, std::size_t fields) { return n * (4 + 8 + 1 + 1 + 4 + 8 * fields); }

}  // namespace

std::string_view SampleColumns::message(std::size_t row) const {
  for (const auto& [r, text] : messages) {
    if (r == row) return text;
    if (r > row) break;
  }
  return {};
}

void SampleColumns::Clear(std::size_t fields) {
  field_count = fields;
  offsets.clear();
  theta0_rad.clear();
  statuses.clear();
  roles.clear();
  wall_time_us.clear();
  values.clear();
  messages.clear();
}

void SampleColumns::Append(std::uint32_t offset, double theta0, model::SampleStatus status, SampleRole role,
                           float wall_us, std::span<const double> row, std::string_view message) {
  const auto index = static_cast<std::uint32_t>(offsets.size());
  offsets.push_back(offset);
  theta0_rad.push_back(theta0);
  statuses.push_back(status);
  roles.push_back(role);
  wall_time_us.push_back(wall_us);
  values.insert(values.end(), row.begin(), row.end());
  values.resize(offsets.size() * field_count, 0.0);  // a short row is padded, a long one cut
  if (!message.empty()) messages.emplace_back(index, std::string(message.substr(0, kMaxMessageBytes)));
}

void SampleColumns::AppendRow(const SampleColumns& other, std::size_t row) {
  Append(other.offsets[row], other.theta0_rad[row], other.statuses[row], other.roles[row], other.wall_time_us[row],
         other.row_values(row), other.message(row));
}

namespace {

// One zstd context per thread, kept: ZSTD_compress and ZSTD_decompress make and free one per
// call (a few hundred kB each), which a coordinator receiving hundreds of blocks a second pays.
ZSTD_CCtx* ThreadCompressor() {
  thread_local std::unique_ptr<ZSTD_CCtx, decltype(&ZSTD_freeCCtx)> context(ZSTD_createCCtx(), &ZSTD_freeCCtx);
  return context.get();
}

ZSTD_DCtx* ThreadDecompressor() {
  thread_local std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> context(ZSTD_createDCtx(), &ZSTD_freeDCtx);
  return context.get();
}

}  // namespace

std::vector<std::uint8_t> Pack(const SampleColumns& s, int zstd_level) {
  const std::size_t n = s.size(), fields = s.field_count;
  std::size_t raw_size = FixedBytes(n, fields);
  for (const auto& [row, text] : s.messages) raw_size += 8 + text.size();
  // This thread's buffers, kept between calls: each is fully overwritten, and a fresh one of
  // half a megabyte per batch costs a worker its zero fill and page faults every time.
  thread_local std::vector<std::uint8_t> raw, frame;
  thread_local std::vector<std::uint64_t> words;
  thread_local std::vector<std::uint32_t> small;
  if (raw.size() < raw_size) raw.resize(raw_size);
  if (words.size() < n) words.resize(n);
  if (small.size() < n) small.resize(n);
  std::uint8_t* at = raw.data();
  for (std::size_t i = 0; i < n; ++i) small[i] = s.offsets[i] - (i ? s.offsets[i - 1] : 0);
  PutPlanes(at, n, small.data());
  for (std::size_t i = 0; i < n; ++i) {
    words[i] = std::bit_cast<std::uint64_t>(s.theta0_rad[i]) ^ (i ? std::bit_cast<std::uint64_t>(s.theta0_rad[i - 1]) : 0);
  }
  PutPlanes(at, n, words.data());
  for (std::size_t i = 0; i < n; ++i) *at++ = static_cast<std::uint8_t>(s.statuses[i]);
  for (std::size_t i = 0; i < n; ++i) *at++ = static_cast<std::uint8_t>(s.roles[i]);
  for (std::size_t i = 0; i < n; ++i) {
    small[i] = std::bit_cast<std::uint32_t>(s.wall_time_us[i]) ^ (i ? std::bit_cast<std::uint32_t>(s.wall_time_us[i - 1]) : 0);
  }
  PutPlanes(at, n, small.data());
  for (std::size_t f = 0; f < fields; ++f) {
    std::uint64_t previous = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t bits = std::bit_cast<std::uint64_t>(s.value(i, f));
      words[i] = bits ^ previous;
      previous = bits;
    }
    PutPlanes(at, n, words.data());
  }
  for (const auto& [row, text] : s.messages) {
    Put<std::uint32_t>(at, row);
    Put<std::uint32_t>(at, static_cast<std::uint32_t>(text.size()));
    std::memcpy(at, text.data(), text.size());
    at += text.size();
  }
  const std::size_t bound = ZSTD_compressBound(raw_size);
  if (frame.size() < bound) frame.resize(bound);
  std::size_t frame_size = ZSTD_compressCCtx(ThreadCompressor(), frame.data(), bound, raw.data(), raw_size, zstd_level);
  // Compressing into a buffer of ZSTD_compressBound bytes cannot fail for a valid level.
  if (ZSTD_isError(frame_size)) frame_size = 0;
  std::vector<std::uint8_t> out;
  out.reserve(kHeaderBytes + frame_size);
  out.resize(kHeaderBytes);
  std::uint8_t* header = out.data();
  Put<std::uint32_t>(header, kMagic);
  Put<std::uint32_t>(header, static_cast<std::uint32_t>(n));
  Put<std::uint16_t>(header, static_cast<std::uint16_t>(fields));
  Put<std::uint16_t>(header, 0);
  Put<std::uint32_t>(header, static_cast<std::uint32_t>(s.messages.size()));
  Put<std::uint32_t>(header, static_cast<std::uint32_t>(raw_size));
  out.insert(out.end(), frame.data(), frame.data() + frame_size);  // copied once, not zeroed first
  return out;
}

std::size_t PackedSampleCount(std::span<const std::uint8_t> packed) {
  if (packed.size() < kHeaderBytes) return 0;
  const std::uint8_t* at = packed.data();
  if (Get<std::uint32_t>(at) != kMagic) return 0;
  return Get<std::uint32_t>(at);
}

namespace {

struct Header {
  std::size_t n = 0, fields = 0, message_count = 0, raw_size = 0;
};

// The header of `packed` within the limits, or nothing when it is not a block this build packs.
std::optional<Header> ReadHeader(std::span<const std::uint8_t> packed) {
  if (packed.size() < kHeaderBytes) return std::nullopt;
  const std::uint8_t* at = packed.data();
  if (Get<std::uint32_t>(at) != kMagic) return std::nullopt;
  Header h;
  h.n = Get<std::uint32_t>(at);
  h.fields = Get<std::uint16_t>(at);
  Get<std::uint16_t>(at);
  h.message_count = Get<std::uint32_t>(at);
  h.raw_size = Get<std::uint32_t>(at);
  const std::size_t fixed = FixedBytes(h.n, h.fields);
  if (h.n > kMaxBlockSamples || h.fields > kMaxBlockFields || h.message_count > h.n || h.raw_size < fixed ||
      h.raw_size > fixed + h.message_count * (8 + kMaxMessageBytes)) {
    return std::nullopt;
  }
  return h;
}

// The block's planes, decompressed into this thread's buffer; nullptr when the frame is not the
// size its header says.
const std::uint8_t* Decompress(std::span<const std::uint8_t> packed, const Header& h) {
  const std::uint8_t* frame = packed.data() + kHeaderBytes;
  const std::size_t frame_size = packed.size() - kHeaderBytes;
  if (ZSTD_getFrameContentSize(frame, frame_size) != h.raw_size) return nullptr;
  thread_local std::vector<std::uint8_t> raw;
  // At least one byte, so an empty block's planes are a real (non-null) address.
  if (raw.size() < std::max<std::size_t>(h.raw_size, 1)) raw.resize(std::max<std::size_t>(h.raw_size, 1));
  const std::size_t got = ZSTD_decompressDCtx(ThreadDecompressor(), raw.data(), h.raw_size, frame, frame_size);
  if (ZSTD_isError(got) || got != h.raw_size) return nullptr;
  return raw.data();
}

// Decodes the columns every reader needs (offsets, angles, statuses, roles) into `s`, a
// SampleColumns or a SampleSummary. False for a status or role number beyond its enum.
template <typename Columns>
bool DecodeKeys(const std::uint8_t*& in, std::size_t n, Columns& s) {
  // Every column is overwritten: resized, not cleared first, so a reused batch's buffers are not
  // zero-filled again (that fill was a tenth of a receiver's time).
  s.offsets.resize(n);
  GetPlanes(in, n, s.offsets.data());
  for (std::size_t i = 1; i < n; ++i) s.offsets[i] += s.offsets[i - 1];
  thread_local std::vector<std::uint64_t> words;
  words.resize(n);
  GetPlanes(in, n, words.data());
  s.theta0_rad.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i) words[i] ^= words[i - 1];
    s.theta0_rad[i] = std::bit_cast<double>(words[i]);
  }
  s.statuses.resize(n);
  s.roles.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (in[i] > kLastStatus) return false;
    s.statuses[i] = static_cast<model::SampleStatus>(in[i]);
  }
  in += n;
  for (std::size_t i = 0; i < n; ++i) {
    if (in[i] > kLastRole) return false;
    s.roles[i] = static_cast<SampleRole>(in[i]);
  }
  in += n;
  return true;
}

// Checks the messages that end a block, from `in` to `end` exactly, and keeps them in `out` when
// given: each a row in range, ascending, within the length limit.
bool ReadMessages(const std::uint8_t* in, const std::uint8_t* end, std::size_t n, std::size_t count,
                  std::vector<std::pair<std::uint32_t, std::string>>* out) {
  std::int64_t last_row = -1;
  for (std::size_t m = 0; m < count; ++m) {
    if (end - in < 8) return false;
    const std::uint32_t row = Get<std::uint32_t>(in), length = Get<std::uint32_t>(in);
    if (row >= n || static_cast<std::int64_t>(row) <= last_row || length > kMaxMessageBytes ||
        static_cast<std::size_t>(end - in) < length) {
      return false;
    }
    if (out) out->emplace_back(row, std::string(reinterpret_cast<const char*>(in), length));
    last_row = row;
    in += length;
  }
  return in == end;
}

// Marks which rows have only finite outputs, from the value planes (one output after another,
// 8 byte planes each). An output's bits are the running XOR of its delta words, and XOR works
// byte by byte, so byte plane p alone gives byte p of every value. A double is NaN or infinite
// exactly when its 11 exponent bits are all ones: the low 7 bits of byte 7 and the high 4 of byte 6.
// Eight rows at a time, as the bytes of one 64-bit word (SWAR); the rest one by one.
void MarkFinite(const std::uint8_t* values, std::size_t n, std::size_t fields, std::vector<std::uint8_t>& finite) {
  constexpr std::uint64_t kOnes = 0x0101010101010101u, kHigh = 0x8080808080808080u, kLow7 = 0x7f7f7f7f7f7f7f7fu;
  const std::size_t words = n / 8;
  thread_local std::vector<std::uint64_t> bad;  // 0x80 in byte j of word w: row 8w + j is not finite
  bad.assign(words, 0);
  finite.assign(n, 1);
  // The XOR of bytes 0..j of `x` in each byte j, continued from the last byte before it.
  auto running_xor = [](std::uint64_t x, std::uint8_t before) {
    x ^= x << 8;
    x ^= x << 16;
    x ^= x << 32;
    return x ^ (before * kOnes);
  };
  for (std::size_t f = 0; f < fields; ++f) {
    const std::uint8_t* byte6 = values + (f * 8 + 6) * n;
    const std::uint8_t* byte7 = byte6 + n;
    std::uint8_t low = 0, high = 0;
    for (std::size_t w = 0; w < words; ++w) {
      std::uint64_t lo, hi;
      std::memcpy(&lo, byte6 + 8 * w, 8);
      std::memcpy(&hi, byte7 + 8 * w, 8);
      lo = running_xor(lo, low);
      hi = running_xor(hi, high);
      low = static_cast<std::uint8_t>(lo >> 56);
      high = static_cast<std::uint8_t>(hi >> 56);
      // A byte of `v` is zero exactly when that row's exponent is all ones; the classic exact
      // zero-byte test then sets its top bit.
      const std::uint64_t v = ~((hi | kHigh) & (lo | 0x0f0f0f0f0f0f0f0fu));
      bad[w] |= ~(((v & kLow7) + kLow7) | v | kLow7);
    }
    for (std::size_t i = 8 * words; i < n; ++i) {
      low ^= byte6[i];
      high ^= byte7[i];
      if (((high | 0x80) & (low | 0x0f)) == 0xff) finite[i] = 0;
    }
  }
  for (std::size_t i = 0; i < 8 * words; ++i) {
    if ((bad[i / 8] >> (8 * (i % 8) + 7)) & 1) finite[i] = 0;
  }
}

// A block read as far as its key columns: the header, where the planes after the keys begin (wall
// times, then outputs, then messages) and where they end.
struct Opened {
  Header header;
  const std::uint8_t* after_keys;
  const std::uint8_t* end;
};

// Reads the header, decompresses, and decodes the key columns into `s`; nothing when the bytes
// are refused.
template <typename Columns>
std::optional<Opened> OpenBlock(std::span<const std::uint8_t> packed, Columns& s) {
  const std::optional<Header> h = ReadHeader(packed);
  if (!h) return std::nullopt;
  const std::uint8_t* raw = Decompress(packed, *h);
  if (!raw) return std::nullopt;
  s.field_count = h->fields;
  const std::uint8_t* in = raw;
  if (!DecodeKeys(in, h->n, s)) return std::nullopt;
  return Opened{*h, in, raw + h->raw_size};
}

}  // namespace

bool Unpack(std::span<const std::uint8_t> packed, SampleColumns& s) {
  s.messages.clear();
  const std::optional<Opened> block = OpenBlock(packed, s);
  if (!block) return false;
  const std::size_t n = block->header.n, fields = block->header.fields;
  const std::uint8_t* in = block->after_keys;
  thread_local std::vector<std::uint32_t> small;
  small.resize(n);
  GetPlanes(in, n, small.data());
  s.wall_time_us.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i) small[i] ^= small[i - 1];
    s.wall_time_us[i] = std::bit_cast<float>(small[i]);
  }
  thread_local std::vector<std::uint64_t> words;
  words.resize(n);
  s.values.resize(n * fields);
  for (std::size_t f = 0; f < fields; ++f) {
    GetPlanes(in, n, words.data());
    std::uint64_t previous = 0;
    for (std::size_t i = 0; i < n; ++i) {
      previous ^= words[i];
      s.values[i * fields + f] = std::bit_cast<double>(previous);
    }
  }
  return ReadMessages(in, block->end, n, block->header.message_count, &s.messages);
}

bool UnpackSummary(std::span<const std::uint8_t> packed, SampleSummary& s) {
  const std::optional<Opened> block = OpenBlock(packed, s);
  if (!block) return false;
  const Header& h = block->header;
  const std::uint8_t* in = block->after_keys + h.n * sizeof(std::uint32_t);  // wall times: any bits are accepted
  MarkFinite(in, h.n, h.fields, s.finite);
  in += h.n * h.fields * sizeof(std::uint64_t);
  return ReadMessages(in, block->end, h.n, h.message_count, nullptr);
}

}  // namespace hopsweep::protocol
