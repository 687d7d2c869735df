#include "pilco/report/web_assets.hpp"

#include <array>

// Each file becomes a read-only symbol pair (start, end) through the assembler's .incbin, which
// reads the file when this source is compiled (CMake makes the files dependencies of it).
#define PILCO_EMBED(symbol, path)                                                       \
  __asm__(".section .rodata\n.global " #symbol "\n.balign 16\n" #symbol ":\n.incbin \"" \
          path "\"\n.global " #symbol "_end\n" #symbol "_end:\n.byte 0\n.previous\n")

PILCO_EMBED(pilco_asset_vega, PILCO_ASSET_VEGA);
PILCO_EMBED(pilco_asset_vega_licence, PILCO_ASSET_VEGA_LICENSE);
PILCO_EMBED(pilco_asset_vega_lite, PILCO_ASSET_VEGA_LITE);
PILCO_EMBED(pilco_asset_vega_lite_licence, PILCO_ASSET_VEGA_LITE_LICENSE);
PILCO_EMBED(pilco_asset_vega_embed, PILCO_ASSET_VEGA_EMBED);
PILCO_EMBED(pilco_asset_vega_embed_licence, PILCO_ASSET_VEGA_EMBED_LICENSE);
PILCO_EMBED(pilco_asset_report_js, PILCO_ASSET_REPORT_JS);
PILCO_EMBED(pilco_asset_report_css, PILCO_ASSET_REPORT_CSS);

extern "C" {
extern const char pilco_asset_vega[], pilco_asset_vega_end[];
extern const char pilco_asset_vega_licence[], pilco_asset_vega_licence_end[];
extern const char pilco_asset_vega_lite[], pilco_asset_vega_lite_end[];
extern const char pilco_asset_vega_lite_licence[], pilco_asset_vega_lite_licence_end[];
extern const char pilco_asset_vega_embed[], pilco_asset_vega_embed_end[];
extern const char pilco_asset_vega_embed_licence[], pilco_asset_vega_embed_licence_end[];
extern const char pilco_asset_report_js[], pilco_asset_report_js_end[];
extern const char pilco_asset_report_css[], pilco_asset_report_css_end[];
}

namespace pilco {

namespace {

std::string_view between(const char* begin, const char* end) {
  return {begin, static_cast<std::size_t>(end - begin)};
}

}  // namespace

std::span<const WebLibrary> webLibraries() {
  static const std::array<WebLibrary, 3> libraries{{
      {"vega", PILCO_ASSET_VEGA_VERSION, "BSD-3-Clause", between(pilco_asset_vega, pilco_asset_vega_end),
       between(pilco_asset_vega_licence, pilco_asset_vega_licence_end)},
      {"vega-lite", PILCO_ASSET_VEGA_LITE_VERSION, "BSD-3-Clause",
       between(pilco_asset_vega_lite, pilco_asset_vega_lite_end),
       between(pilco_asset_vega_lite_licence, pilco_asset_vega_lite_licence_end)},
      {"vega-embed", PILCO_ASSET_VEGA_EMBED_VERSION, "BSD-3-Clause",
       between(pilco_asset_vega_embed, pilco_asset_vega_embed_end),
       between(pilco_asset_vega_embed_licence, pilco_asset_vega_embed_licence_end)},
  }};
  return libraries;
}

std::string_view reportScript() { return between(pilco_asset_report_js, pilco_asset_report_js_end); }
std::string_view reportStyle() { return between(pilco_asset_report_css, pilco_asset_report_css_end); }

}  // namespace pilco
