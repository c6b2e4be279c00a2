# The README's recipe for a user's build of the flight library, run as written by
# tools/consumer-check (--recipe-only: the stand-alone library built, installed and checked,
# without the consumers), for the target (.text <= 32 KiB, no static data) and for the host
# (optimized, assertions off). Hooked from tests/CMakeLists.txt into the host build.
if(ACS_SANITIZE OR ACS_COVERAGE)
  return()  # builds the library on its own, uninstrumented: once, in the plain host build
endif()
foreach(arch target host)
  add_test(NAME consumer_recipe_${arch}
    COMMAND ${PROJECT_SOURCE_DIR}/tools/consumer-check --${arch}-only --recipe-only
            --work ${CMAKE_CURRENT_BINARY_DIR}/${arch})
  set_tests_properties(consumer_recipe_${arch} PROPERTIES TIMEOUT 300)
endforeach()
