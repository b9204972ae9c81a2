find_package(GTest REQUIRED)
include(GoogleTest)

# hcut_add_test(NAME SOURCES a.cpp b.cpp LIBS lib... [LABELS l...] [SLOW Suite.Test...])
# One test executable per module folder; every test runs through CTest. The tests named in SLOW
# (gtest names or patterns) carry the label `slow` too: `ctest -LE slow` is the fast suite. A test is
# slow when one run takes 3 s or more in the Release build's `ctest -j2` (README, "Tests").
function(hcut_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS;SLOW" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    HCUT_SHARED_MODELS_DIR="${HCUT_SHARED_MODELS_DIR}"
    HCUT_SHARED_REGRESSIONS_DIR="${HCUT_SHARED_REGRESSIONS_DIR}"
    HCUT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    HCUT_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(ARG_SLOW)
    list(JOIN ARG_SLOW ":" slow_filter)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_FILTER "-${slow_filter}"
                         PROPERTIES LABELS "${ARG_LABELS}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_FILTER "${slow_filter}"
                         PROPERTIES LABELS "${ARG_LABELS};slow")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS "${ARG_LABELS}")
  endif()
endfunction()

# Each module's tests live in tests/<module>/ with their own CMakeLists.txt.
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
