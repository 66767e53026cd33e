#include "client/output/embedded_files.h"

namespace hopsweep::client {

std::optional<std::string_view> OutputAsset(std::string_view name) {
  for (std::size_t i = 0; i < kEmbeddedFileCount; ++i) {
    const EmbeddedFile& f = kEmbeddedFiles[i];
    if (name == f.name) return std::string_view(reinterpret_cast<const char*>(f.data), f.size);
  }
  return std::nullopt;
}

}  // namespace hopsweep::client
