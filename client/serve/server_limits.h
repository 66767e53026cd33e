#pragma once

#include <cstddef>
#include <cstdint>

// Every bound `hopsweep serve` keeps, in one struct: threads, connections, request and response
// sizes, page sizes, live clients and the views cache. Validate() names the field, the value
// and the allowed range, like every other hopsweep input.

namespace hopsweep::serve {

struct ServerLimits {
  int threads = 16;                 // HTTP worker threads; each connection holds one while open
  int max_queued_connections = 64;  // accepted but waiting for a thread; then accept() waits
  int max_live_clients = 8;         // open event streams (each holds a thread): < threads
  double live_stream_max_s = 300;   // an event stream is closed after this long; EventSource reconnects
  double read_timeout_s = 5;        // a client that sends nothing this long is dropped
  double keep_alive_s = 2;          // idle keep-alive connections release their thread after this
  std::size_t max_request_bytes = 256 * 1024;  // body (a submitted spec); larger: 413
  std::size_t max_filter_chars = 2000;         // a --where filter
  std::size_t default_page_rows = 50;          // optima, errors and samples pages
  std::size_t max_page_rows = 1000;
  std::uint64_t max_offset = 100'000;          // offset= is scanned past; after= (an idx) is not
  std::uint64_t max_csv_rows = 10'000'000;     // a CSV download streams, at most this many rows
  std::size_t cache_sweeps = 4;                // sweeps whose views are kept (least recently used go)
  std::size_t cache_bytes = 64u << 20;         // and at most this many bytes of views in all
  double recompute_interval_s = 5;             // a sweep's views are recomputed at most this often
};

// Throws model::ValidationError naming the first field out of range.
void Validate(const ServerLimits& limits);

}  // namespace hopsweep::serve
