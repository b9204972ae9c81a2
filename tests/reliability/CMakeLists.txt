# Reliability (issue 8): the bad-input corpus through the CLI, the stress/property run, and the
# worker-style cancellation test (also run under ThreadSanitizer by scripts/run-tsan.sh).
find_package(CGAL REQUIRED)
hcut_add_test(test_reliability
  SOURCES test_bad_inputs.cpp test_stress.cpp test_cancellation.cpp test_regressions.cpp
  LIBS hcut_pipeline CGAL::CGAL Threads::Threads
  LABELS reliability)
target_include_directories(test_reliability PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(test_reliability hcut)
