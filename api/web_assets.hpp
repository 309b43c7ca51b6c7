// The dashboard's files (web/), embedded in the binary at build time by
// cmake/embed_web_assets.cmake, so the daemon serves them with no file access and no network (the
// plotting library is vendored in web/vendor/, no CDN). Immutable data; thread-safe.
#pragma once

#include <string_view>
#include <vector>

namespace repose::api {

struct WebAsset {
  std::string_view name;  // the file's name: index.html, app.js, d3.min.js, ...
  std::string_view body;
  std::string_view etag;  // a strong tag of the content, quotes included
};

// Every embedded file (generated: web_assets_data.cpp in the build folder).
const std::vector<WebAsset>& web_assets();
// The file of that name, or null.
const WebAsset* find_web_asset(std::string_view name);
// The Content-Type a file is served with, from its extension (text types in UTF-8).
std::string_view media_type_of(std::string_view name);

}  // namespace repose::api
