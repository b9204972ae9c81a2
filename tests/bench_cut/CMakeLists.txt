# Benchmark of the cut methods (not a test): built only with HCUT_BUILD_BENCH.
if(HCUT_BUILD_BENCH)
  add_executable(bench_cut bench_cut.cpp)
  target_link_libraries(bench_cut PRIVATE hcut_cut)
  target_compile_definitions(bench_cut PRIVATE HCUT_SHARED_MODELS_DIR="${HCUT_SHARED_MODELS_DIR}")
endif()
