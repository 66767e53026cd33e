#pragma once

#include <string>
#include <string_view>

// Text that a person typed (spec names, descriptions, filters, messages) is put into HTML only
// through this, in the report and in the dashboard alike: the five characters that can end a
// text node or an attribute value are replaced by entities, so `<script>` in a sweep name is
// shown as text and never run.

namespace hopsweep::client {

// For text nodes and double- or single-quoted attribute values alike.
std::string EscapeHtml(std::string_view text);

}  // namespace hopsweep::client
