# The tests of tools/target_report (the target report's parsers, budgets and exit status) on
# hand-written toolchain output in fixtures/: pytest, run in the host build (hooked from
# tests/CMakeLists.txt) so that they need no cross toolchain. Debian's interpreter, the one
# tools/target-report runs with, is the one that has python3-pytest.
set(ACS_PYTEST_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter with pytest")
add_test(NAME target_report_pytest
  COMMAND ${ACS_PYTEST_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
# Byte-code of the package and of the tests goes to the build tree, not the sources.
set_tests_properties(target_report_pytest PROPERTIES
  ENVIRONMENT "PYTHONPYCACHEPREFIX=${CMAKE_CURRENT_BINARY_DIR}/pycache")
