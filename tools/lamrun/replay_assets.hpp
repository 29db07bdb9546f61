#pragma once
// The replay page's parts, built into lamrun (cmake/embed_assets.cmake): the page's HTML, CSS and
// JavaScript (tools/lamrun/replay/), and three.js with its orbit controls from Debian's
// libjs-three (MIT licence).

namespace lam::replay::assets {

extern const char* const page_html;
extern const char* const page_css;
extern const char* const page_js;
extern const char* const three_js;
extern const char* const orbit_controls_js;

}  // namespace lam::replay::assets
