#include "client/serve/library_assets.h"

#include <cstdlib>
#include <fstream>
#include <iterator>

namespace hopsweep::serve {

const std::vector<LibraryFile>& LibraryFiles() {
  // dygraphs: line charts with hover, zoom and many series, drawn on a canvas; no eval, so
  // the pages keep their script-src 'self' policy (vega compiles its expressions with Function).
  static const std::vector<LibraryFile> kFiles = {
      {"dygraph.min.js", "dygraphs/dygraph.min.js", "libjs-dygraphs"},
      {"dygraph.min.css", "dygraphs/dygraph.min.css", "libjs-dygraphs"},
  };
  return kFiles;
}

std::string LibraryAssets::DefaultDir() {
  const char* dir = std::getenv("HOPSWEEP_JS_DIR");
  return dir && *dir ? dir : "/usr/share/javascript";
}

LibraryAssets LibraryAssets::Load(const std::string& js_dir) {
  LibraryAssets assets;
  for (const LibraryFile& f : LibraryFiles()) {
    const std::string path = js_dir + "/" + std::string(f.path);
    std::ifstream in(path, std::ios::binary);
    std::string body{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (!in.good() && !in.eof()) body.clear();
    if (body.empty()) {
      assets.missing_.push_back(path + " (Debian package " + std::string(f.package) + ")");
      continue;
    }
    assets.bodies_.emplace(std::string(f.name), std::move(body));
  }
  return assets;
}

std::optional<StaticAsset> LibraryAssets::Find(std::string_view name) const {
  const auto it = bodies_.find(name);
  if (it == bodies_.end()) return std::nullopt;
  return StaticAsset{it->first, ContentTypeOf(it->first), it->second};
}

}  // namespace hopsweep::serve
