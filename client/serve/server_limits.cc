#include "client/serve/server_limits.h"

#include <string>


#include "core/model/validation_error.h"

namespace hopsweep::serve {
namespace {

template <typename T>
void Check(const char* field, T value, T lo, T hi, const std::string& range) {
  if (value < lo || value > hi) throw model::ValidationError(field, static_cast<double>(value), range);
}

}  // namespace

void Validate(const ServerLimits& l) {
  Check("--threads", l.threads, 2, 256, "2 to 256");
  Check("max_queued_connections", l.max_queued_connections, 1, 4096, "1 to 4096");
  Check("--max-live-clients", l.max_live_clients, 1, l.threads - 1,
        "1 to threads - 1 (each live client holds a thread)");
  Check("live_stream_max_s", l.live_stream_max_s, 1.0, 86400.0, "1 to 86400 s");
  Check("read_timeout_s", l.read_timeout_s, 0.1, 600.0, "0.1 to 600 s");
  Check("keep_alive_s", l.keep_alive_s, 0.1, 600.0, "0.1 to 600 s");
  Check("max_request_bytes", l.max_request_bytes, std::size_t{1024}, std::size_t{64} << 20, "1 KiB to 64 MiB");
  Check("max_filter_chars", l.max_filter_chars, std::size_t{1}, std::size_t{1} << 20, "1 to 1 Mi");
  Check("max_page_rows", l.max_page_rows, std::size_t{1}, std::size_t{100'000}, "1 to 100000");
  Check("default_page_rows", l.default_page_rows, std::size_t{1}, l.max_page_rows, "1 to max_page_rows");
  Check("max_offset", l.max_offset, std::uint64_t{0}, std::uint64_t{100'000'000}, "0 to 10^8");
  Check("max_csv_rows", l.max_csv_rows, std::uint64_t{1}, std::uint64_t{1'000'000'000}, "1 to 10^9");
  Check("--cache-sweeps", l.cache_sweeps, std::size_t{1}, std::size_t{1000}, "1 to 1000");
  Check("cache_bytes", l.cache_bytes, std::size_t{1} << 20, std::size_t{16} << 30, "1 MiB to 16 GiB");
  Check("--recompute-interval", l.recompute_interval_s, 0.1, 3600.0, "0.1 to 3600 s");
}

}  // namespace hopsweep::serve
