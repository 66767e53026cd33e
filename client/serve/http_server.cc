#include "client/serve/http_server.h"

#include <httplib.h>

#include <cctype>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <thread>

#include "core/model/user_error.h"
#include "client/serve/dashboard.h"
#include "core/model/validation_error.h"

namespace hopsweep::serve {
namespace {

// cpp-httplib's pool with a bounded queue: enqueue() waits while max_queued tasks wait, so a
// flood of connections is held by the kernel's listen backlog, not by our memory.
class BoundedPool : public httplib::TaskQueue {
 public:
  BoundedPool(int threads, int max_queued) : max_queued_(static_cast<std::size_t>(max_queued)) {
    for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { Work(); });
  }
  void enqueue(std::function<void()> fn) override {
    std::unique_lock lock(mutex_);
    room_.wait(lock, [&] { return jobs_.size() < max_queued_ || shutdown_; });
    jobs_.push_back(std::move(fn));
    work_.notify_one();
  }
  void shutdown() override {
    {
      std::lock_guard lock(mutex_);
      shutdown_ = true;
    }
    work_.notify_all();
    room_.notify_all();
    for (std::thread& t : threads_) t.join();
  }

 private:
  void Work() {
    for (;;) {
      std::function<void()> fn;
      {
        std::unique_lock lock(mutex_);
        work_.wait(lock, [&] { return !jobs_.empty() || shutdown_; });
        if (jobs_.empty()) return;
        fn = std::move(jobs_.front());
        jobs_.pop_front();
        room_.notify_one();
      }
      fn();
    }
  }

  std::size_t max_queued_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable work_, room_;
  std::deque<std::function<void()>> jobs_;
  bool shutdown_ = false;
};

HttpRequest ToRequest(const httplib::Request& req) {
  HttpRequest out;
  out.method = req.method;
  out.path = req.path;
  for (const auto& [k, v] : req.params) out.params.emplace(k, v);
  for (const auto& [k, v] : req.headers) {
    std::string name = k;
    for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    out.headers.emplace(name, v);
  }
  out.body = req.body;
  return out;
}

// Left to itself, cpp-httplib answers a browser (which offers br) with brotli at its default
// quality 11: ~0.15 s of CPU for a 30 KB page and ~0.4-0.8 s for a 250 KB SVG figure on this
// machine, against ~3-10 ms for gzip with a ratio within 25 % of it. The library has no switch
// for this and compresses whatever a handler returns (an already gzipped body twice), so the
// offer of br is taken out of the request before the library reads it: it then uses gzip.
// (The Request is the library's own non-const object, handed to the handler as const.)
void DropBrotliOffer(const httplib::Request& req) {
  auto& headers = const_cast<httplib::Request&>(req).headers;  // names compare case-blind
  for (auto [it, end] = headers.equal_range("Accept-Encoding"); it != end; ++it) {
    std::string& offer = it->second;
    for (std::size_t at = offer.find("br"); at != std::string::npos; at = offer.find("br")) offer.replace(at, 2, "identity");
  }
}

void Fill(HttpReply reply, httplib::Response& res) {
  res.status = reply.status;
  for (const auto& [k, v] : reply.headers) res.set_header(k, v);
  if (!reply.stream) {
    res.set_content(reply.body, reply.content_type);
    return;
  }
  auto stream = std::move(reply.stream);
  res.set_chunked_content_provider(reply.content_type, [stream](std::size_t, httplib::DataSink& sink) {
    const ChunkWriter write = [&sink](std::string_view piece) {
      return sink.is_writable() && sink.write(piece.data(), piece.size());
    };
    try {
      stream(write);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "hopsweep serve: a streamed reply failed: %s\n", e.what());
      return false;  // the client sees a cut stream, not a well-formed end
    }
    sink.done();
    return true;
  });
}

}  // namespace

ListenAddress ParseListen(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
    throw model::ValidationError("--listen", text, "HOST:PORT, e.g. 127.0.0.1:8080 or [::1]:8080");
  }
  ListenAddress a;
  a.host = text.substr(0, colon);
  if (a.host.size() > 2 && a.host.front() == '[' && a.host.back() == ']') a.host = a.host.substr(1, a.host.size() - 2);
  const std::string port = text.substr(colon + 1);
  bool digits = port.size() <= 5;
  for (char ch : port) digits = digits && std::isdigit(static_cast<unsigned char>(ch));
  if (!digits || std::stoi(port) > 65535) throw model::ValidationError("--listen port", port, "0 to 65535 (0: any free port)");
  a.port = std::stoi(port);
  return a;
}

struct HttpServer::Impl {
  httplib::Server server;
};

HttpServer::HttpServer(ServeContext& context, const ServerLimits& limits) : impl_(std::make_unique<Impl>()) {
  httplib::Server& s = impl_->server;
  s.new_task_queue = [limits] { return new BoundedPool(limits.threads, limits.max_queued_connections); };
  s.set_payload_max_length(limits.max_request_bytes);
  // SO_REUSEADDR only: cpp-httplib's default also sets SO_REUSEPORT, and a second server on the
  // same port then silently shares the connections instead of failing to bind.
  s.set_socket_options([](socket_t sock) {
    const int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  auto seconds = [](double s) { return std::chrono::microseconds(static_cast<long long>(s * 1e6)); };
  s.set_read_timeout(seconds(limits.read_timeout_s));
  s.set_write_timeout(seconds(limits.read_timeout_s));
  s.set_keep_alive_timeout(static_cast<time_t>(std::max(1.0, limits.keep_alive_s)));
  const httplib::Server::Handler handle = [&context](const httplib::Request& req, httplib::Response& res) {
    Fill(Dispatch(context, ToRequest(req)), res);
  };
  s.set_pre_routing_handler([](const httplib::Request& req, httplib::Response&) {
    DropBrotliOffer(req);
    return httplib::Server::HandlerResponse::Unhandled;
  });
  for (auto add : {&httplib::Server::Get, &httplib::Server::Post, &httplib::Server::Put, &httplib::Server::Patch,
                   &httplib::Server::Delete}) {
    (s.*add)(".*", handle);
  }
  s.Options(".*", handle);
  // The library's own refusals (no body yet) get the JSON error shape too.
  s.set_error_handler(httplib::Server::HandlerWithResponse([](const httplib::Request&, httplib::Response& res) {
    if (!res.body.empty() || res.is_chunked_content_provider_) return httplib::Server::HandlerResponse::Unhandled;
    const std::string why = res.status == 413   ? "the request body is larger than this server accepts"
                            : res.status == 414 ? "the request URI is too long"
                                                : "the request was refused (" + std::to_string(res.status) + ")";
    const HttpReply reply = ErrorReply(res.status, why);
    res.set_content(reply.body, reply.content_type);
    return httplib::Server::HandlerResponse::Handled;
  }));
}

HttpServer::~HttpServer() = default;

int HttpServer::Bind(const ListenAddress& a) {
  httplib::Server& s = impl_->server;
  const int port = a.port == 0 ? s.bind_to_any_port(a.host) : (s.bind_to_port(a.host, a.port) ? a.port : -1);
  if (port <= 0) throw UserError("cannot listen on " + a.host + ":" + std::to_string(a.port) + " (in use, or not an address of this machine)");
  return port;
}

void HttpServer::Run() { impl_->server.listen_after_bind(); }
void HttpServer::Stop() { impl_->server.stop(); }

}  // namespace hopsweep::serve
