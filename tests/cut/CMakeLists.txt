file(GLOB cut_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
hcut_add_test(test_cut
  SOURCES ${cut_test_sources}
  LIBS hcut_cut
  LABELS cut
  SLOW Locus.GeneratedGenusTwoAndThree Locus.RankDoesNotDependOnThreshold)
