# Assembles the console page in the build tree, the folder acs-ground serves: the page's own
# files, the Open MCT view's under openmct/, under vendor/ the files they use of their npm
# packages (three, uPlot; Open MCT under vendor/openmct/, its fonts and images beside it as
# its style sheet names them), installed by `npm ci` from the committed package-lock.json,
# and dictionary.json, written by acs-dictionary from the flight code's tables. No CDN: the
# pages load only from there.
set(ACS_PAGE_SRC ${CMAKE_CURRENT_LIST_DIR})
set(ACS_PAGE_DIR ${CMAKE_BINARY_DIR}/console-page)
set(ACS_PAGE_NPM ${CMAKE_BINARY_DIR}/console-page-npm)
file(GLOB ACS_PAGE_FILES CONFIGURE_DEPENDS
  ${ACS_PAGE_SRC}/*.html ${ACS_PAGE_SRC}/*.js ${ACS_PAGE_SRC}/*.css ${ACS_PAGE_SRC}/*.svg)
file(GLOB ACS_OPENMCT_FILES CONFIGURE_DEPENDS
  ${ACS_PAGE_SRC}/openmct/*.html ${ACS_PAGE_SRC}/openmct/*.js ${ACS_PAGE_SRC}/openmct/*.css)
set(ACS_PAGE_VENDOR
  ${ACS_PAGE_NPM}/node_modules/three/build/three.module.js
  ${ACS_PAGE_NPM}/node_modules/three/build/three.core.js
  ${ACS_PAGE_NPM}/node_modules/uplot/dist/uPlot.esm.js
  ${ACS_PAGE_NPM}/node_modules/uplot/dist/uPlot.min.css)
set(ACS_OPENMCT_DIST ${ACS_PAGE_NPM}/node_modules/openmct/dist)
# The library, its theme, the search worker it starts, and its licence (kept, not served).
set(ACS_OPENMCT_VENDOR
  ${ACS_OPENMCT_DIST}/openmct.js
  ${ACS_OPENMCT_DIST}/espressoTheme.css
  ${ACS_OPENMCT_DIST}/inMemorySearchWorker.js
  ${ACS_PAGE_NPM}/node_modules/openmct/LICENSE.md)
set(ACS_OPENMCT_FONTS
  ${ACS_OPENMCT_DIST}/fonts/Open-MCT-Symbols-12px.woff
  ${ACS_OPENMCT_DIST}/fonts/Open-MCT-Symbols-16px.woff)
set(ACS_OPENMCT_IMAGES
  ${ACS_OPENMCT_DIST}/images/logo-openmct.svg
  ${ACS_OPENMCT_DIST}/images/logo-openmct-shdw.svg
  ${ACS_OPENMCT_DIST}/images/logo-nasa.svg)

add_custom_command(
  OUTPUT ${ACS_PAGE_NPM}/node_modules/.package-lock.json ${ACS_PAGE_VENDOR}
         ${ACS_OPENMCT_VENDOR} ${ACS_OPENMCT_FONTS} ${ACS_OPENMCT_IMAGES}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ACS_PAGE_NPM}
  COMMAND ${CMAKE_COMMAND} -E copy ${ACS_PAGE_SRC}/package.json ${ACS_PAGE_SRC}/package-lock.json
          ${ACS_PAGE_NPM}
  COMMAND ${NPM} ci --no-audit --no-fund --loglevel=error --prefix ${ACS_PAGE_NPM}
  DEPENDS ${ACS_PAGE_SRC}/package.json ${ACS_PAGE_SRC}/package-lock.json
  COMMENT "npm ci: the console page's packages"
  VERBATIM)
add_custom_command(
  OUTPUT ${ACS_PAGE_DIR}/.assembled
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${ACS_PAGE_DIR}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ACS_PAGE_DIR}/vendor
  COMMAND ${CMAKE_COMMAND} -E copy ${ACS_PAGE_FILES} ${ACS_PAGE_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy ${ACS_PAGE_VENDOR} ${ACS_PAGE_DIR}/vendor
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ACS_PAGE_DIR}/openmct
          ${ACS_PAGE_DIR}/vendor/openmct/fonts ${ACS_PAGE_DIR}/vendor/openmct/images
  COMMAND ${CMAKE_COMMAND} -E copy ${ACS_OPENMCT_FILES} ${ACS_PAGE_DIR}/openmct
  COMMAND ${CMAKE_COMMAND} -E copy ${ACS_OPENMCT_VENDOR} ${ACS_PAGE_DIR}/vendor/openmct
  COMMAND ${CMAKE_COMMAND} -E copy ${ACS_OPENMCT_FONTS} ${ACS_PAGE_DIR}/vendor/openmct/fonts
  COMMAND ${CMAKE_COMMAND} -E copy ${ACS_OPENMCT_IMAGES} ${ACS_PAGE_DIR}/vendor/openmct/images
  COMMAND acs-dictionary --out ${ACS_PAGE_DIR}/dictionary.json
  COMMAND ${CMAKE_COMMAND} -E touch ${ACS_PAGE_DIR}/.assembled
  DEPENDS ${ACS_PAGE_FILES} ${ACS_OPENMCT_FILES} ${ACS_PAGE_VENDOR} ${ACS_OPENMCT_VENDOR}
          ${ACS_OPENMCT_FONTS} ${ACS_OPENMCT_IMAGES} acs-dictionary
  COMMENT "Assembling the console page in ${ACS_PAGE_DIR}"
  VERBATIM)
add_custom_target(acs-console-page ALL DEPENDS ${ACS_PAGE_DIR}/.assembled)
