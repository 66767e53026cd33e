#pragma once

#include "client/serve/http_types.h"
#include "client/serve/routes.h"
#include "client/serve/serve_context.h"

// The dashboard as one function from request to reply: routing, the Host check, the control
// token, and the mapping of failures to JSON errors with a 4xx/5xx status. The HTTP library
// calls only Dispatch (http_server.cc).

namespace hopsweep::serve {

HttpReply Dispatch(ServeContext& context, const HttpRequest& request);

// The handlers behind the routes (api_handlers.cc and html_pages.cc); `route` is matched.
HttpReply HandleApi(ServeContext& context, const Route& route, const HttpRequest& request);
HttpReply HandlePage(ServeContext& context, const Route& route, const HttpRequest& request);

// Whether a request's Host header may reach a server bound to `listen_host`: for a loopback
// address only the loopback names (a page elsewhere that rebinds its own name to 127.0.0.1 is
// refused); any Host for a server bound to another address.
bool HostAllowed(const std::string& host_header, const std::string& listen_host);

// Whether `authorization` is "Bearer TOKEN" with this token (compared in constant time).
bool BearerMatches(const std::string& authorization, const std::string& token);

}  // namespace hopsweep::serve
