# Reliability (issue 8): the bad-input corpus through the CLI, regressions, run_pipeline's own
# cancellation, the stress/property run (its geodesic fields against CGAL, the reference), and the
# viewer's worker under cancellation. The cancellation tests also run under ThreadSanitizer
# (scripts/run-tsan.sh).
hcut_add_test(test_reliability
  SOURCES test_bad_inputs.cpp test_pipeline_cancellation.cpp test_regressions.cpp
  LIBS hcut_pipeline Threads::Threads
  LABELS reliability
  SLOW Cancellation.CancelAtRandomMomentsNeverYieldsAPartialResult ViewerBadInput.ScreenshotOfABadFileFailsWithoutAPng)
target_include_directories(test_reliability PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(test_reliability hcut)

# The viewer's Worker running the viewer's compute job: needs the viewer's GL-free libraries.
if(TARGET hcut_viewer_jobs)
  hcut_add_test(test_cancellation SOURCES test_cancellation.cpp LIBS hcut_viewer_jobs Threads::Threads
                LABELS reliability)
  target_include_directories(test_cancellation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
else()
  message(STATUS "viewer not built: the worker cancellation test (test_cancellation) is disabled")
endif()

find_package(CGAL QUIET)
if(NOT CGAL_FOUND)
  message(STATUS "CGAL not found: the stress run (test_stress) is disabled")
  return()
endif()
hcut_add_test(test_stress SOURCES test_stress.cpp LIBS hcut_pipeline CGAL::CGAL LABELS reliability cgal
              SLOW Stress.EveryCutIsAVerifiedDiskAndEveryMapFlipFree Stress.TreeCutsAreVerifiedDisksWithTwoGLoops)
target_include_directories(test_stress PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
