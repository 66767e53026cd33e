#include "client/serve/http_types.h"

#include <nlohmann/json.hpp>

namespace hopsweep::serve {

std::string HttpRequest::Param(const std::string& name, const std::string& fallback) const {
  const auto it = params.find(name);
  return it == params.end() ? fallback : it->second;
}

std::string HttpRequest::Header(const std::string& lower_name) const {
  const auto it = headers.find(lower_name);
  return it == headers.end() ? "" : it->second;
}

HttpReply ErrorReply(int status, const std::string& message) {
  // replace: a message quoting a non-UTF-8 request byte must not make the error itself fail.
  const std::string body =
      nlohmann::ordered_json{{"error", message}, {"status", status}}.dump(-1, ' ', false,
                                                                         nlohmann::json::error_handler_t::replace);
  return JsonReply(body, status);
}

HttpReply JsonReply(const std::string& json_text, int status) {
  HttpReply reply;
  reply.status = status;
  reply.content_type = "application/json";
  reply.body = json_text;
  return reply;
}

HttpReply HtmlReply(std::string html, int status) {
  HttpReply reply;
  reply.status = status;
  reply.content_type = "text/html; charset=utf-8";
  reply.body = std::move(html);
  return reply;
}

}  // namespace hopsweep::serve
