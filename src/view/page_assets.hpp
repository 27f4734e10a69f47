// The text the viewer page is made of, inlined at build time by cmake/embed_view_assets.cmake:
// the page template and its script (src/view/view_page.html, view_app.js) and, where
// node_modules was installed, three.js and its OrbitControls from the npm package.
#pragma once

#include <string_view>

namespace geoskel::detail {

extern const bool kThreeJsEmbedded;  ///< false when node_modules/three was missing
extern const std::string_view kThreeJsVersion;
extern const std::string_view kThreeCoreJs;       ///< three/build/three.core.js
extern const std::string_view kThreeModuleJs;     ///< three/build/three.module.js
extern const std::string_view kOrbitControlsJs;   ///< three/examples/jsm/controls/OrbitControls.js
extern const std::string_view kViewPageTemplate;  ///< src/view/view_page.html
extern const std::string_view kViewAppJs;         ///< src/view/view_app.js

}  // namespace geoskel::detail
