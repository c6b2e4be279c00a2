# The ground console: unit tests of its parts, and its tests in a real headless Chromium
# (playwright-core under node --test) against real acs-ground, acs-fsw and acs-plant
# processes. The browser tests share one DDS domain, the first after the SIL tests' (tests/sil),
# so they run one at a time (RESOURCE_LOCK).
acs_add_cpputest(ground_units SOURCES test_ground.cpp LIBS acs::ground)
# The flight code's dictionary, as acs-dictionary writes it into the page folder.
target_compile_definitions(ground_units PRIVATE
  ACS_DICTIONARY_JSON="${CMAKE_BINARY_DIR}/console-page/dictionary.json")
add_dependencies(ground_units acs-console-page)
# The core and its tests build without Fast DDS: checked on the link closure at configure
# time, and on the binaries built (nothing of Fast DDS needed or referenced; acs-ground and the
# bus adapter are the check's own controls).
acs_require_no_dds(ground_units)
add_test(NAME ground_core_without_dds
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/without_dds.sh $<TARGET_FILE:ground_units>
          $<TARGET_FILE:acs_ground> $<TARGET_FILE:acs-ground>
          $<TARGET_FILE:acs_ground_bus>)
set_tests_properties(ground_core_without_dds PROPERTIES LABELS fast)
# The bus mapping of what the console sends and reads, through the real CDR encoding.
acs_add_cpputest(ground_wire_units SOURCES test_ground_wire.cpp LIBS acs::bus)

# The bridge's and the console's refusals at start (exit 2); the console's SIL joins the
# browser tests' domain for a moment.
set(ground_domain ${ACS_TEST_DOMAIN_AFTER_SIL})
add_test(NAME ground_flags
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_flags.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
          ${ground_domain})
set_tests_properties(ground_flags PROPERTIES RESOURCE_LOCK acs_ground_domain)

# A stand-in for the FSW's command handling and events (the file says its rule), for
# commands.test.mjs: it reports the bits it received and leaves a command unanswered (LOST).
add_executable(ground_probe ground_probe.cpp)
target_link_libraries(ground_probe PRIVATE acs_options acs::bus acs_warnings)

# The tests' npm packages (package-lock.json), installed in the build tree beside copies of
# the test files, so that their imports resolve there.
set(node_dir ${CMAKE_CURRENT_BINARY_DIR}/node)
find_program(NODE node REQUIRED)
find_program(NPM npm REQUIRED)
add_custom_command(
  OUTPUT ${node_dir}/node_modules/.package-lock.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${node_dir}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${node_dir}
  COMMAND ${NPM} ci --no-audit --no-fund --loglevel=error --prefix ${node_dir}
  DEPENDS package.json package-lock.json
  COMMENT "npm ci: the console tests' packages"
  VERBATIM)
add_custom_target(ground_test_packages ALL DEPENDS ${node_dir}/node_modules/.package-lock.json)
foreach(file lib.mjs console.test.mjs commands.test.mjs e2e_slew.test.mjs restart.test.mjs
    limits.test.mjs console_csm.test.mjs openmct.test.mjs bench.mjs)
  configure_file(${file} ${node_dir}/${file} COPYONLY)
endforeach()

set(ground_env
  "ACS_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  "ACS_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "ACS_NODE=${NODE}"
  "ACS_GROUND_DOMAIN=${ground_domain}"
  "ACS_GROUND_ARTIFACTS=${CMAKE_CURRENT_BINARY_DIR}/artifacts")
# acs_add_ground_test(NAME FILE): one browser test file as a CTest test. Their COST makes
# CTest start their one-at-a-time chain first, beside the rest, not as the run's tail.
function(acs_add_ground_test name file)
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_node_test.sh ${node_dir}/${file})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${ground_env}" TIMEOUT 600
    SKIP_RETURN_CODE 77 RESOURCE_LOCK acs_ground_domain COST 1000)
endfunction()
acs_add_ground_test(ground_console console.test.mjs)
acs_add_ground_test(ground_commands commands.test.mjs)
acs_add_ground_test(ground_e2e_slew e2e_slew.test.mjs)
acs_add_ground_test(ground_fsw_restart restart.test.mjs)
acs_add_ground_test(ground_limits limits.test.mjs)
acs_add_ground_test(ground_console_csm console_csm.test.mjs)
# Open MCT on the bridge: the dictionary's tree, live and historical values, a replay.
acs_add_ground_test(ground_openmct openmct.test.mjs)
