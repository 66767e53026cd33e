#include "client/serve/sample_query.h"

#include <ostream>
#include <streambuf>

#include "client/output/result_printer.h"
#include "core/store/sweep_json.h"
#include "core/store/where_filter.h"

namespace hopsweep::serve {
namespace {

// Thrown from a row callback to end a Query early (its statement is RAII, so this is safe).
struct StopQuery {};

constexpr std::size_t kCsvBufferBytes = 64 * 1024;

// An ostream buffer that hands full 64 KiB pieces to a ChunkWriter; remembers a refused write.
class ChunkBuffer : public std::streambuf {
 public:
  explicit ChunkBuffer(const ChunkWriter& write) : write_(write) { buffer_.reserve(kCsvBufferBytes); }
  bool Flush() {
    if (!buffer_.empty() && !gone_) gone_ = !write_(buffer_);
    buffer_.clear();
    return !gone_;
  }
  bool gone() const { return gone_; }

 protected:
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    buffer_.append(s, static_cast<std::size_t>(n));
    if (buffer_.size() >= kCsvBufferBytes) Flush();
    return n;
  }
  int_type overflow(int_type ch) override {
    if (ch != traits_type::eof()) buffer_ += static_cast<char>(ch);
    if (buffer_.size() >= kCsvBufferBytes) Flush();
    return ch;
  }

 private:
  const ChunkWriter& write_;
  std::string buffer_;
  bool gone_ = false;
};

// The filter with "idx > after" added, compiled by the same compiler so the column reference
// is the one Query expects.
store::SqlFilter After(store::SqlFilter filter, std::uint64_t after) {
  store::SqlFilter idx = store::CompileFilter("idx > 0", store::ResultsStore::QueryColumns());
  idx.values = {static_cast<double>(after)};
  if (filter.sql.empty()) return idx;
  filter.sql = "(" + filter.sql + ") AND " + idx.sql;
  filter.values.push_back(idx.values[0]);
  return filter;
}

}  // namespace

store::SqlFilter CompileWhere(const std::string& where) {
  try {
    return store::CompileFilter(where, store::ResultsStore::QueryColumns());
  } catch (const store::FilterError& e) {
    throw ApiError(400, e.what());
  }
}

SamplePage QuerySamples(store::ResultsStore& store, const std::string& sweep_id, const std::string& where,
                        const PageRequest& page) {
  SamplePage out;
  out.columns = store::ResultsStore::QueryColumns();
  store::SqlFilter filter = CompileWhere(where);
  if (page.after) filter = After(std::move(filter), *page.after);
  const std::size_t idx_col = store::ResultsStore::ColumnIndex("idx");
  std::uint64_t skipped = 0;
  try {
    store.Query(sweep_id, filter, [&](const std::vector<store::ResultsStore::Cell>& cells) {
      if (skipped < page.offset) {
        ++skipped;
        return;
      }
      if (out.rows.size() == page.limit) {
        out.more = true;
        throw StopQuery{};
      }
      nlohmann::json row = nlohmann::json::array();
      for (const auto& cell : cells) row.push_back(nlohmann::json(store::CellToJson(cell)));
      out.rows.push_back(std::move(row));
    });
  } catch (const StopQuery&) {
  }
  if (out.more && !out.rows.empty()) out.next_after = out.rows.back()[idx_col].get<std::uint64_t>();
  return out;
}

std::uint64_t StreamSamplesCsv(store::ResultsStore& store, const std::string& sweep_id,
                               const store::SqlFilter& filter, std::uint64_t max_rows, const ChunkWriter& write) {
  ChunkBuffer buffer(write);
  std::ostream out(&buffer);
  client::RowPrinter printer(client::RowFormat::kCsv, store::ResultsStore::QueryColumns(), out);
  std::uint64_t rows = 0;
  try {
    store.Query(sweep_id, filter, [&](const std::vector<store::ResultsStore::Cell>& cells) {
      if (rows == max_rows || buffer.gone()) throw StopQuery{};
      nlohmann::ordered_json row = nlohmann::ordered_json::array();
      for (const auto& cell : cells) row.push_back(store::CellToJson(cell));
      printer.Row(row);
      ++rows;
    });
  } catch (const StopQuery&) {
  }
  printer.Finish();
  buffer.Flush();
  return rows;
}

}  // namespace hopsweep::serve
