#pragma once

#include <memory>
#include <string>

#include "client/serve/serve_context.h"

// The dashboard's HTTP edge on cpp-httplib: the one file that includes httplib.h. Every
// request of any method goes to Dispatch; the library's own refusals (a body over
// max_request_bytes: 413, a malformed request: 400, a URI over 8 KiB: 414) get the same JSON
// error body. Connections are served by `threads` threads from a bounded queue: past
// max_queued_connections waiting, accept() waits too, and the kernel's backlog holds the rest.

namespace hopsweep::serve {

struct ListenAddress {
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port (Bind returns it)
};

// "HOST:PORT" or "[V6]:PORT"; throws model::ValidationError naming --listen.
ListenAddress ParseListen(const std::string& text);

class HttpServer {
 public:
  HttpServer(ServeContext& context, const ServerLimits& limits);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Returns the port bound; throws UserError when the address cannot be bound.
  int Bind(const ListenAddress& address);
  void Run();   // serves until Stop()
  void Stop();  // from any thread

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hopsweep::serve
