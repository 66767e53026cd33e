#pragma once

#include <optional>
#include <string_view>

// The dashboard's JS and CSS, compiled into the program (client/serve/assets/, embedded by
// embed_assets.cmake at build time): the pages work offline and no file is ever read from disk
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

// What the generated file defines.
struct EmbeddedFile {
  const char* name;
  const unsigned char* data;
  std::size_t size;
};
extern const EmbeddedFile kEmbeddedFiles[];
extern const std::size_t kEmbeddedFileCount;

}  // namespace hopsweep::serve
