#pragma once

// The web assets compiled into caper_report at build time (report/CMakeLists.txt,
// embed_assets.cmake): the esbuild bundle of report/web/src with three.js and uPlot, the styles and
// the page template.

#include <string>

namespace caper::report::internal {

const std::string& ReportScript();
const std::string& ReportStyle();
const std::string& ReportTemplate();
const std::string& UplotStyle();

}  // namespace caper::report::internal
