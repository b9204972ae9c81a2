find_package(GTest REQUIRED)
include(GoogleTest)

# hcut_add_test(NAME SOURCES a.cpp b.cpp LIBS lib... [LABELS l...] [SLOW Suite.Test...])
# One test executable per module folder; every test runs through CTest. The tests named in SLOW
# (full gtest names) carry the label `slow` too: `ctest -LE slow` is the fast suite. A test is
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
  # Labels are set by a ctest-time script after discovery: gtest_discover_tests' PROPERTIES would
  # split a list of labels into separate properties.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_LIST ${name}_TESTS)
  set(labels_script "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS [==[${ARG_LABELS}]==])\nendif()\n")
  foreach(slow_test ${ARG_SLOW})
    string(APPEND labels_script "list(FIND ${name}_TESTS [==[${slow_test}]==] index)\nif(index GREATER -1)\n"
           "  set_tests_properties([==[${slow_test}]==] PROPERTIES LABELS [==[${ARG_LABELS};slow]==])\n"
           "else()\n  message(WARNING [==[${name}: no test ${slow_test} to label slow]==])\nendif()\n")
  endforeach()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake "${labels_script}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
endfunction()

# Each module's tests live in tests/<module>/ with their own CMakeLists.txt.
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
