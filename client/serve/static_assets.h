#pragma once

#include <optional>
#include <string_view>

#include "client/output/embedded_files.h"

// The dashboard's JS (client/serve/assets/) and the stylesheet it shares with the report
// (client/output/assets/hopsweep.css), compiled into the program at build time
// (client/output/embed_files.cmake): the pages work offline and no file is ever read from disk
// for a URL.

namespace hopsweep::serve {

struct StaticAsset {
  std::string_view name;          // e.g. "dashboard.js"
  std::string_view content_type;  // from the extension
  std::string_view body;
};

// The Content-Type for a file name's extension (.js, .css, .svg; else octet-stream).
std::string_view ContentTypeOf(std::string_view name);

// Exactly one of the embedded names, or nothing.
std::optional<StaticAsset> FindAsset(std::string_view name);

inline constexpr std::string_view kSharedStylesheet = "hopsweep.css";

// What the generated file defines (client/serve's own files).
using client::EmbeddedFile;
extern const EmbeddedFile kEmbeddedFiles[];
extern const std::size_t kEmbeddedFileCount;

}  // namespace hopsweep::serve
