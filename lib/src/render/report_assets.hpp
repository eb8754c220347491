// The report page's style sheet and script (docs/rendering.md), kept as files of their own —
// render/report_page.css and render/report_page.js, readable and checkable as CSS and JavaScript
// — and compiled into the library from them (lib/CMakeLists.txt writes report_assets.cpp).
#pragma once

namespace cagecheck::detail {

extern const char* const kReportStyle;   ///< the page's <style>
extern const char* const kReportScript;  ///< the page's <script>: slider and witness animation

}  // namespace cagecheck::detail
