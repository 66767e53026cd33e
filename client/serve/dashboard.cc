#include "client/serve/dashboard.h"

#include <cstdio>

#include "client/serve/static_assets.h"
#include "core/model/validation_error.h"
#include "core/spec/spec_error.h"
#include "core/store/sqlite.h"

namespace hopsweep::serve {
namespace {

bool IsLoopback(const std::string& host) {
  return host == "127.0.0.1" || host == "localhost" || host == "::1" || host == "[::1]" ||
         host.rfind("127.", 0) == 0;
}

// The host part of a Host header ("name:port", "[v6]:port", or without a port).
std::string HostName(const std::string& header) {
  if (!header.empty() && header[0] == '[') {
    const auto close = header.find(']');
    return close == std::string::npos ? header : header.substr(0, close + 1);
  }
  return header.substr(0, header.find(':'));
}

bool IsControl(RouteKind kind) { return kind == RouteKind::kSubmit || kind == RouteKind::kCancel; }

HttpReply AssetReply(const ServeContext& context, const std::string& name) {
  std::optional<StaticAsset> asset = FindAsset(name);
  if (!asset && context.libraries) asset = context.libraries->Find(name);
  if (!asset) return ErrorReply(404, "no asset named " + name);
  HttpReply reply;
  reply.content_type = std::string(asset->content_type);
  reply.body = std::string(asset->body);
  reply.headers.emplace_back("Cache-Control", "max-age=300");
  return reply;
}

HttpReply Answer(ServeContext& context, const HttpRequest& request) {
  if (!HostAllowed(request.Header("host"), context.listen_host)) {
    return ErrorReply(403, "Host '" + request.Header("host") + "' is not this server's name (bound to " +
                               context.listen_host + ")");
  }
  const RouteMatch match = MatchRoute(request.method, request.path);
  if (!match.route) {
    if (match.error == RouteError::kMethodNotAllowed) {
      HttpReply reply = ErrorReply(405, request.method + " is not allowed on " + request.path + ": use " + match.allowed);
      reply.headers.emplace_back("Allow", match.allowed);
      return reply;
    }
    return ErrorReply(404, "no such page or endpoint: " + request.path);
  }
  const Route& route = *match.route;
  if (IsControl(route.kind)) {
    if (!context.control.allowed) {
      return ErrorReply(403, "this dashboard is read-only: start hopsweep serve with --allow-control to submit or cancel");
    }
    if (!BearerMatches(request.Header("authorization"), context.control.token)) {
      HttpReply reply = ErrorReply(401, "submit and cancel need the header 'Authorization: Bearer TOKEN' with the "
                                        "token hopsweep serve printed at start (or read from --token-file)");
      reply.headers.emplace_back("WWW-Authenticate", "Bearer");
      return reply;
    }
  }
  if (route.kind == RouteKind::kAsset) return AssetReply(context, route.name);
  switch (route.kind) {
    case RouteKind::kSweepsPage:
    case RouteKind::kSweepPage:
    case RouteKind::kQueryPage:
    case RouteKind::kDesignPage:
      return HandlePage(context, route, request);
    default:
      return HandleApi(context, route, request);
  }
}

}  // namespace

bool HostAllowed(const std::string& host_header, const std::string& listen_host) {
  if (!IsLoopback(listen_host)) return true;
  return !host_header.empty() && IsLoopback(HostName(host_header));
}

bool BearerMatches(const std::string& authorization, const std::string& token) {
  const std::string prefix = "Bearer ";
  if (token.empty() || authorization.rfind(prefix, 0) != 0) return false;
  const std::string given = authorization.substr(prefix.size());
  unsigned char differ = given.size() == token.size() ? 0 : 1;
  for (std::size_t i = 0; i < token.size(); ++i) {
    differ |= static_cast<unsigned char>(token[i] ^ (i < given.size() ? given[i] : 0));
  }
  return differ == 0;
}

HttpReply Dispatch(ServeContext& context, const HttpRequest& request) {
  HttpReply reply;
  try {
    reply = Answer(context, request);
  } catch (const ApiError& e) {
    reply = ErrorReply(e.status(), e.what());
  } catch (const spec::SpecError& e) {
    reply = ErrorReply(400, e.what());
  } catch (const model::ValidationError& e) {
    reply = ErrorReply(400, e.what());
  } catch (const store::StoreError& e) {
    reply = ErrorReply(503, std::string("the results database cannot be read now: ") + e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hopsweep serve: internal error on %s %s: %s\n", request.method.c_str(),
                 request.path.c_str(), e.what());
    reply = ErrorReply(500, std::string("internal error: ") + e.what());
  }
  reply.headers.emplace_back("X-Content-Type-Options", "nosniff");
  return reply;
}

}  // namespace hopsweep::serve
