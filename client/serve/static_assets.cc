#include "client/serve/static_assets.h"

namespace hopsweep::serve {

std::string_view ContentTypeOf(std::string_view name) {
  auto ends = [&](std::string_view ext) {
    return name.size() >= ext.size() && name.substr(name.size() - ext.size()) == ext;
  };
  if (ends(".js")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  if (ends(".svg")) return "image/svg+xml";
  return "application/octet-stream";
}

std::optional<StaticAsset> FindAsset(std::string_view name) {
  for (std::size_t i = 0; i < kEmbeddedFileCount; ++i) {
    const EmbeddedFile& f = kEmbeddedFiles[i];
    if (name == f.name) {
      return StaticAsset{f.name, ContentTypeOf(name), {reinterpret_cast<const char*>(f.data), f.size}};
    }
  }
  // The stylesheet is the report's too: client/output's; its templates are not served.
  if (name == kSharedStylesheet) return StaticAsset{kSharedStylesheet, ContentTypeOf(name), *client::OutputAsset(name)};
  return std::nullopt;
}

}  // namespace hopsweep::serve
