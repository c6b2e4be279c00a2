# Assembles the console page in the build tree, the folder acs-ground serves: the page's own
# files and, under vendor/, the files it uses of its npm packages (three, uPlot), installed
# by `npm ci` from the committed package-lock.json, and dictionary.json, written by
# acs-dictionary from the flight code's tables. No CDN: the page loads only from there.
set(ACS_PAGE_SRC ${CMAKE_CURRENT_LIST_DIR})
set(ACS_PAGE_DIR ${CMAKE_BINARY_DIR}/console-page)
set(ACS_PAGE_NPM ${CMAKE_BINARY_DIR}/console-page-npm)
file(GLOB ACS_PAGE_FILES CONFIGURE_DEPENDS
  ${ACS_PAGE_SRC}/*.html ${ACS_PAGE_SRC}/*.js ${ACS_PAGE_SRC}/*.css ${ACS_PAGE_SRC}/*.svg)
set(ACS_PAGE_VENDOR
  ${ACS_PAGE_NPM}/node_modules/three/build/three.module.js
  ${ACS_PAGE_NPM}/node_modules/three/build/three.core.js
  ${ACS_PAGE_NPM}/node_modules/uplot/dist/uPlot.esm.js
  ${ACS_PAGE_NPM}/node_modules/uplot/dist/uPlot.min.css)

add_custom_command(
  OUTPUT ${ACS_PAGE_NPM}/node_modules/.package-lock.json ${ACS_PAGE_VENDOR}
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
  COMMAND acs-dictionary --out ${ACS_PAGE_DIR}/dictionary.json
  COMMAND ${CMAKE_COMMAND} -E touch ${ACS_PAGE_DIR}/.assembled
  DEPENDS ${ACS_PAGE_FILES} ${ACS_PAGE_VENDOR} acs-dictionary
  COMMENT "Assembling the console page in ${ACS_PAGE_DIR}"
  VERBATIM)
add_custom_target(acs-console-page ALL DEPENDS ${ACS_PAGE_DIR}/.assembled)
