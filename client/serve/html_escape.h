#pragma once

#include <string>
#include <string_view>

#include "client/output/html_escape.h"

// Text that a person typed goes into the dashboard's HTML only through client::EscapeHtml, and
// into the links it builds only through EscapeUrlComponent.

namespace hopsweep::serve {

using client::EscapeHtml;

// A query-string component: every byte outside [A-Za-z0-9-_.~] as %XX (for links we build).
std::string EscapeUrlComponent(std::string_view text);

}  // namespace hopsweep::serve
