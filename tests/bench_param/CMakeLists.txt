# Parameterization benchmark (not a test): time per face, iterations, ratio to one mean-value solve.
if(HCUT_BUILD_BENCH)
  add_executable(bench_param bench_param.cpp)
  target_link_libraries(bench_param PRIVATE hcut_param)
  target_include_directories(bench_param PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(bench_param PRIVATE HCUT_SHARED_MODELS_DIR="${HCUT_SHARED_MODELS_DIR}")
endif()
