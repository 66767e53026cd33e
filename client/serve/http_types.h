#pragma once

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

// The dashboard's own request and reply, independent of the HTTP library: handlers take an
// HttpRequest and return an HttpReply, so every handler is tested without a socket, and the
// one file that knows cpp-httplib (http_server.cc) converts both ways.

namespace hopsweep::serve {

struct HttpRequest {
  std::string method = "GET";
  std::string path;                                // percent-decoded, without the query string
  std::multimap<std::string, std::string> params;  // query string, decoded
  std::map<std::string, std::string> headers;      // names in lower case
  std::string body;

  // The first value of a query parameter, or `fallback`.
  std::string Param(const std::string& name, const std::string& fallback = "") const;
  bool HasParam(const std::string& name) const { return params.count(name) > 0; }
  std::string Header(const std::string& lower_name) const;
};

// Writes one piece of a streamed body; false when the client has gone (stop producing).
using ChunkWriter = std::function<bool(std::string_view)>;

struct HttpReply {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;
  // When set, the body is produced by this (chunked transfer), not taken from `body`.
  std::function<void(const ChunkWriter&)> stream;
};

// A request the server refuses, with the status and the message of its JSON error body.
class ApiError : public std::runtime_error {
 public:
  ApiError(int status, const std::string& message) : std::runtime_error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

// {"error": message, "status": status} with that status.
HttpReply ErrorReply(int status, const std::string& message);
HttpReply JsonReply(const std::string& json_text, int status = 200);
HttpReply HtmlReply(std::string html, int status = 200);

}  // namespace hopsweep::serve
