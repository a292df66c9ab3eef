#pragma once
// Files compiled into the program (cmake/rrrt_embed.cmake), so that an
// installed rrrt writes viewer pages with nothing to find at run time.
#include <string>

namespace rrrt::app::embedded {

std::string three_js();        ///< Debian's libjs-three: three.min.js (r111)
std::string orbit_controls();  ///< its examples/js/controls/OrbitControls.js
std::string viewer_html();     ///< apps/common/viewer/viewer.html, the page's template
std::string viewer_js();       ///< apps/common/viewer/viewer.js, the page's script

}  // namespace rrrt::app::embedded
