# Benchmark of the Python module's overhead (not a test): bench_python.py times hcut.cut against
# bench_pipeline_call, the same call in C++. Built only with HCUT_BUILD_BENCH and the module.
if(HCUT_BUILD_BENCH AND TARGET hcut_python)
  add_executable(bench_pipeline_call bench_pipeline_call.cpp)
  target_link_libraries(bench_pipeline_call PRIVATE hcut_pipeline)
endif()
