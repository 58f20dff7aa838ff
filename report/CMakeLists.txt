# caper_report: `caper report DIR` (report.html with a three.js replay and uPlot plots, PNGs by
# gnuplot). The JavaScript comes from the npm registry at build time: `npm ci` into the build tree
# from the committed package-lock.json, esbuild bundles report/web/src with three and uPlot into one
# minified script, and embed_assets.cmake compiles it into the library. Embedding at build time
# (rather than reading an installed copy at `caper report` time) keeps the binary self-contained: it
# writes the same page from any folder, with no install step and no path to find.
find_program(CAPER_NPM npm)
find_program(CAPER_NODE node)
if(NOT CAPER_NPM OR NOT CAPER_NODE)
  message(FATAL_ERROR "caper_report needs node and npm (scripts/install-deps installs them)")
endif()

set(web_src ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(web_bin ${CMAKE_CURRENT_BINARY_DIR}/web)
file(MAKE_DIRECTORY ${web_bin})
set(npm_stamp ${web_bin}/node_modules/.caper-npm-ci)
add_custom_command(
  OUTPUT ${npm_stamp}
  COMMAND ${CMAKE_COMMAND} -E copy ${web_src}/package.json ${web_src}/package-lock.json ${web_bin}
  COMMAND ${CAPER_NPM} ci --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${npm_stamp}
  WORKING_DIRECTORY ${web_bin}
  DEPENDS ${web_src}/package.json ${web_src}/package-lock.json
  COMMENT "npm ci: three, uPlot, esbuild, puppeteer-core for the report")

file(GLOB web_js CONFIGURE_DEPENDS ${web_src}/src/*.js)
set(bundle ${web_bin}/report.js)
# The sources are copied next to node_modules so that esbuild resolves `three` from the build tree.
add_custom_command(
  OUTPUT ${bundle}
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${web_src}/src ${web_bin}/src
  COMMAND ${web_bin}/node_modules/.bin/esbuild ${web_bin}/src/app.js --bundle --minify
          --format=iife --target=es2020 --legal-comments=eof --log-level=warning
          --outfile=${bundle}
  WORKING_DIRECTORY ${web_bin}
  DEPENDS ${npm_stamp} ${web_js}
  COMMENT "esbuild: bundling the report's JavaScript")

set(assets_cc ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc)
set(asset_list "ReportScript=${bundle}|ReportStyle=${web_src}/src/style.css|ReportTemplate=${web_src}/src/template.html|UplotStyle=${web_bin}/node_modules/uplot/dist/uPlot.min.css")
add_custom_command(
  OUTPUT ${assets_cc}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${assets_cc} "-DASSETS=${asset_list}" -P
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${bundle} ${web_src}/src/style.css ${web_src}/src/template.html
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the report's web assets"
  VERBATIM)

# The browser test's node script imports puppeteer-core: it runs from the build tree's web folder.
configure_file(${web_src}/test/browser_check.mjs ${web_bin}/browser_check.mjs COPYONLY)

file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(caper_report ${report_sources} ${assets_cc})
target_include_directories(caper_report PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                               $<INSTALL_INTERFACE:${CAPER_INCLUDE_INSTALL_DIR}>)
target_link_libraries(caper_report PUBLIC caper_models nlohmann_json::nlohmann_json)
target_compile_features(caper_report PUBLIC cxx_std_20)
caper_set_warnings(caper_report)
caper_compile_in_batches(caper_report)
caper_install_library(caper_report)
# Where the test finds node_modules and browser_check.mjs.
set(CAPER_REPORT_WEB_DIR ${web_bin} CACHE INTERNAL "build-tree folder of the report's npm packages")
