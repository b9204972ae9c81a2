find_package(GTest REQUIRED)
include(GoogleTest)

# hcut_add_test(NAME SOURCES a.cpp b.cpp LIBS lib... [LABELS l...])
# One test executable per module folder; every test runs through CTest.
function(hcut_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    HCUT_SHARED_MODELS_DIR="${HCUT_SHARED_MODELS_DIR}"
    HCUT_SHARED_REGRESSIONS_DIR="${HCUT_SHARED_REGRESSIONS_DIR}"
    HCUT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    HCUT_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# Each module's tests live in tests/<module>/ with their own CMakeLists.txt.
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
