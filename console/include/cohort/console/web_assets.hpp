#pragma once
/// The console's page: the files of console/web/ (HTML, CSS, ES modules), built into
/// the program so that mlab serves them wherever it is installed, with no internet.

#include <span>
#include <string_view>

namespace cohort::console {

struct WebAsset {
  std::string_view path;          ///< As requested: "/index.html", "/map.js".
  std::string_view content_type;  ///< "text/javascript; charset=utf-8", ...
  std::string_view bytes;
};

/// Every file of the page; "/index.html" among them.
std::span<const WebAsset> web_assets();

/// The file at `path` ("/" is "/index.html"), or null.
const WebAsset* find_web_asset(std::string_view path);

}  // namespace cohort::console
