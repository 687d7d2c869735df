#pragma once
// The files the report page is made of, embedded in the program at build time so that a
// report can be written anywhere, offline: the pinned charting libraries (fetched by
// cmake/WebAssets.cmake) with their licences, and the report's own script and style sheet
// (lib/pilco/report/web/).
#include <span>
#include <string_view>

namespace pilco {

struct WebLibrary {
  std::string_view name, version, licenceName;
  std::string_view script;   ///< the minified browser bundle
  std::string_view licence;  ///< its licence text
};

/// Vega, Vega-Lite and vega-embed, in the order the page loads them.
[[nodiscard]] std::span<const WebLibrary> webLibraries();
[[nodiscard]] std::string_view reportScript();
[[nodiscard]] std::string_view reportStyle();

}  // namespace pilco
