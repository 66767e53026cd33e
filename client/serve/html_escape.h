#pragma once

#include <string>
#include <string_view>

// Text that a person typed goes into the dashboard's HTML only through its templates (which
// escape every value with client::EscapeHtml, client/output/html_template.h), and into the
// links it builds only through EscapeUrlComponent.

namespace hopsweep::serve {

// A query-string component: every byte outside [A-Za-z0-9-_.~] as %XX (for links we build).
std::string EscapeUrlComponent(std::string_view text);

}  // namespace hopsweep::serve
