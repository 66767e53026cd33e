#include "core/protocol/sample_block.h"

#include <zstd.h>

#include <bit>
#include <cstring>
#include <memory>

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
  std::vector<std::uint8_t> raw(raw_size);
  std::uint8_t* at = raw.data();
  std::vector<std::uint64_t> words(n);
  std::vector<std::uint32_t> small(n);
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
  std::vector<std::uint8_t> out(kHeaderBytes + ZSTD_compressBound(raw_size));
  std::uint8_t* header = out.data();
  Put<std::uint32_t>(header, kMagic);
  Put<std::uint32_t>(header, static_cast<std::uint32_t>(n));
  Put<std::uint16_t>(header, static_cast<std::uint16_t>(fields));
  Put<std::uint16_t>(header, 0);
  Put<std::uint32_t>(header, static_cast<std::uint32_t>(s.messages.size()));
  Put<std::uint32_t>(header, static_cast<std::uint32_t>(raw_size));
  const std::size_t frame = ZSTD_compressCCtx(ThreadCompressor(), out.data() + kHeaderBytes, out.size() - kHeaderBytes,
                                               raw.data(), raw_size, zstd_level);
  // Compressing into a buffer of ZSTD_compressBound bytes cannot fail for a valid level.
  out.resize(kHeaderBytes + (ZSTD_isError(frame) ? 0 : frame));
  return out;
}

std::size_t PackedSampleCount(std::span<const std::uint8_t> packed) {
  if (packed.size() < kHeaderBytes) return 0;
  const std::uint8_t* at = packed.data();
  if (Get<std::uint32_t>(at) != kMagic) return 0;
  return Get<std::uint32_t>(at);
}

bool Unpack(std::span<const std::uint8_t> packed, SampleColumns& s) {
  if (packed.size() < kHeaderBytes) return false;
  const std::uint8_t* at = packed.data();
  if (Get<std::uint32_t>(at) != kMagic) return false;
  const std::size_t n = Get<std::uint32_t>(at), fields = Get<std::uint16_t>(at);
  Get<std::uint16_t>(at);
  const std::size_t message_count = Get<std::uint32_t>(at), raw_size = Get<std::uint32_t>(at);
  const std::size_t fixed = FixedBytes(n, fields);
  if (n > kMaxBlockSamples || fields > kMaxBlockFields || message_count > n || raw_size < fixed ||
      raw_size > fixed + message_count * (8 + kMaxMessageBytes)) {
    return false;
  }
  const std::uint8_t* frame = packed.data() + kHeaderBytes;
  const std::size_t frame_size = packed.size() - kHeaderBytes;
  if (ZSTD_getFrameContentSize(frame, frame_size) != raw_size) return false;
  thread_local std::vector<std::uint8_t> raw;
  raw.resize(raw_size);
  const std::size_t got = ZSTD_decompressDCtx(ThreadDecompressor(), raw.data(), raw_size, frame, frame_size);
  if (ZSTD_isError(got) || got != raw_size) return false;

  // Every column is overwritten below: resized, not cleared first, so a reused batch's buffers
  // are not zero-filled again (that fill was a tenth of a receiver's time).
  s.field_count = fields;
  s.messages.clear();
  const std::uint8_t* in = raw.data();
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
  thread_local std::vector<std::uint32_t> small;
  small.resize(n);
  GetPlanes(in, n, small.data());
  s.wall_time_us.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i) small[i] ^= small[i - 1];
    s.wall_time_us[i] = std::bit_cast<float>(small[i]);
  }
  s.values.resize(n * fields);
  for (std::size_t f = 0; f < fields; ++f) {
    GetPlanes(in, n, words.data());
    std::uint64_t previous = 0;
    for (std::size_t i = 0; i < n; ++i) {
      previous ^= words[i];
      s.values[i * fields + f] = std::bit_cast<double>(previous);
    }
  }
  const std::uint8_t* end = raw.data() + raw_size;
  for (std::size_t m = 0; m < message_count; ++m) {
    if (end - in < 8) return false;
    const std::uint32_t row = Get<std::uint32_t>(in), length = Get<std::uint32_t>(in);
    const bool ascending = s.messages.empty() || row > s.messages.back().first;
    if (row >= n || !ascending || length > kMaxMessageBytes || static_cast<std::size_t>(end - in) < length) return false;
    s.messages.emplace_back(row, std::string(reinterpret_cast<const char*>(in), length));
    in += length;
  }
  return in == end;
}

}  // namespace hopsweep::protocol
