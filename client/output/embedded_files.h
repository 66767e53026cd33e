#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

// Files compiled into a program at build time (client/output/embed_files.cmake): the pages work
// offline and nothing is read from disk to render one. client/output embeds the HTML templates
// and the one stylesheet (assets/); client/serve its JS.

namespace hopsweep::client {

// What a generated file defines, one per embedded file.
struct EmbeddedFile {
  const char* name;  // the file's name, e.g. "table.mustache"
  const unsigned char* data;
  std::size_t size;
};
extern const EmbeddedFile kEmbeddedFiles[];
extern const std::size_t kEmbeddedFileCount;

// One of client/output's embedded files by name, or nothing.
std::optional<std::string_view> OutputAsset(std::string_view name);

}  // namespace hopsweep::client
