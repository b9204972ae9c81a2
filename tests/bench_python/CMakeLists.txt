# Benchmark of the Python module's overhead (not a test): bench_python.py times hcut.cut against
# the same call in C++ (libbench_pipeline_call.so, loaded into the same process with ctypes).
# Built only with HCUT_BUILD_BENCH and the module.
if(HCUT_BUILD_BENCH AND TARGET hcut_python)
  add_library(bench_pipeline_call MODULE bench_pipeline_call.cpp)
  target_link_libraries(bench_pipeline_call PRIVATE hcut_pipeline)
  set_target_properties(bench_pipeline_call PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                        CXX_VISIBILITY_PRESET hidden)
endif()
