#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "client/serve/static_assets.h"

// Plotting libraries the dashboard uses from Debian's packages (not compiled in: they are
// Debian's files, updated by Debian). Read once when the server starts, from a fixed table of
// paths under the JavaScript folder (/usr/share/javascript, or $HOPSWEEP_JS_DIR), so a URL
// never names a file on disk. A missing library is not an error: the server starts, says what
// is missing, and the pages keep their static figures.

namespace hopsweep::serve {

struct LibraryFile {
  std::string_view name;      // under /assets/
  std::string_view path;      // below the JavaScript folder
  std::string_view package;   // the Debian package that ships it
};

// dygraph.min.js and dygraph.min.css of libjs-dygraphs.
const std::vector<LibraryFile>& LibraryFiles();

class LibraryAssets {
 public:
  // Reads every file of LibraryFiles() under `js_dir`; what cannot be read is listed in missing().
  static LibraryAssets Load(const std::string& js_dir);
  // The folder to read from: $HOPSWEEP_JS_DIR when set, else /usr/share/javascript.
  static std::string DefaultDir();

  std::optional<StaticAsset> Find(std::string_view name) const;
  // "PATH (Debian package PKG)" of each file that could not be read.
  const std::vector<std::string>& missing() const { return missing_; }

 private:
  std::map<std::string, std::string, std::less<>> bodies_;
  std::vector<std::string> missing_;
};

}  // namespace hopsweep::serve
