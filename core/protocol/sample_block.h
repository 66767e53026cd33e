#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/model/sample.h"
#include "core/protocol/states.h"

// The samples of one result batch, column by column, and their packed form: what a worker sends
// and what the results database stores, byte for byte (one row per batch). Packing delta-codes
// each column against the previous sample (XOR for doubles: the neighbours along a theta0 line
// share sign, exponent and leading mantissa bytes), splits every multi-byte column into byte
// planes, and compresses the lot with zstd. Every double reads back bit-identical.

namespace hopsweep::protocol {

struct SampleColumns {
  std::size_t field_count = 0;               // outputs per sample (model::SampleFields().size())
  std::vector<std::uint32_t> offsets;        // idx - begin, one per sample
  std::vector<double> theta0_rad;            // the angle each was computed at
  std::vector<model::SampleStatus> statuses;
  std::vector<SampleRole> roles;
  std::vector<float> wall_time_us;           // the worker's time per sample (a diagnostic)
  std::vector<double> values;                // row-major: values[i * field_count + f]
  // The samples that carry a message (why a status is not ok), by row, ascending.
  std::vector<std::pair<std::uint32_t, std::string>> messages;

  std::size_t size() const { return offsets.size(); }
  double value(std::size_t row, std::size_t field) const { return values[row * field_count + field]; }
  std::span<const double> row_values(std::size_t row) const {
    return {values.data() + row * field_count, field_count};
  }
  // The message of `row`, or empty.
  std::string_view message(std::size_t row) const;

  void Clear(std::size_t fields);
  void Append(std::uint32_t offset, double theta0_rad, model::SampleStatus status, SampleRole role,
              float wall_time_us, std::span<const double> values, std::string_view message);
  // Appends row `row` of `other` (same field count).
  void AppendRow(const SampleColumns& other, std::size_t row);

  bool operator==(const SampleColumns&) const = default;
};

// Limits a packed block must respect, so a hostile one cannot make a receiver allocate without
// bound: far above a job's 2048 samples and the model's ~30 outputs.
inline constexpr std::size_t kMaxBlockSamples = 1u << 20;
inline constexpr std::size_t kMaxBlockFields = 256;
inline constexpr std::size_t kMaxMessageBytes = 4096;

// zstd level 1: the fastest level already takes most of the gain on these planes.
std::vector<std::uint8_t> Pack(const SampleColumns& samples, int zstd_level = 1);

// Unpacks into `out` (its buffers are reused). False, with `out` unspecified, for bytes that are
// not a block this build packs or break a limit above; never throws or reads out of bounds.
bool Unpack(std::span<const std::uint8_t> packed, SampleColumns& out);

// What a receiver checks of each sample of a block, without expanding its outputs: its offset,
// angle, status and role, and whether every output is finite. Reused like SampleColumns.
struct SampleSummary {
  std::size_t field_count = 0;
  std::vector<std::uint32_t> offsets;
  std::vector<double> theta0_rad;
  std::vector<model::SampleStatus> statuses;
  std::vector<SampleRole> roles;
  std::vector<std::uint8_t> finite;  // 1 when every output of the row is finite

  std::size_t size() const { return offsets.size(); }
};

// Unpacks the summary of a block: true exactly when Unpack would accept the same bytes, with the
// same offsets, angles, statuses and roles. Cheaper than Unpack by most of its work: the outputs'
// finiteness is read from two byte planes per output (the sign-and-exponent bytes), not decoded.
bool UnpackSummary(std::span<const std::uint8_t> packed, SampleSummary& out);

// The sample count of a packed block from its header alone; 0 when it is not one.
std::size_t PackedSampleCount(std::span<const std::uint8_t> packed);

}  // namespace hopsweep::protocol
