# The pipeline's own pieces: geometry images, the Hausdorff distance, the automatic source, cut
# augmentation.
file(GLOB pipeline_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
hcut_add_test(test_pipeline
  SOURCES ${pipeline_test_sources}
  LIBS hcut_pipeline
  LABELS pipeline)
