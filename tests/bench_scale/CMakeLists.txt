# Scale run of the whole pipeline (not a test): built only with HCUT_BUILD_BENCH.
if(HCUT_BUILD_BENCH)
  add_executable(bench_scale bench_scale.cpp)
  target_link_libraries(bench_scale PRIVATE hcut_pipeline)
endif()
if(HCUT_BUILD_BENCH)
  add_executable(bench_shorten bench_shorten.cpp)
  target_link_libraries(bench_shorten PRIVATE hcut_cut)
endif()
