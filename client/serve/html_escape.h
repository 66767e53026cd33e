#pragma once

#include <string>
#include <string_view>

// Text that a person typed (spec names, descriptions, filters, messages) is put into HTML only
// through these: the five characters that can end a text node or an attribute value are
// replaced by entities, so `<script>` in a sweep name is shown as text and never run.

namespace hopsweep::serve {

// For text nodes and double- or single-quoted attribute values alike.
std::string EscapeHtml(std::string_view text);

// A query-string component: every byte outside [A-Za-z0-9-_.~] as %XX (for links we build).
std::string EscapeUrlComponent(std::string_view text);

}  // namespace hopsweep::serve
