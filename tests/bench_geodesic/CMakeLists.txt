# bench_geodesic: ours vs CGAL's Surface_mesh_shortest_path on the same models and sources (a
# benchmark, not a test: built only with HCUT_BUILD_BENCH).
if(HCUT_BUILD_BENCH)
  find_package(CGAL REQUIRED)
  add_executable(bench_geodesic bench_geodesic.cpp)
  target_include_directories(bench_geodesic PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(bench_geodesic PRIVATE hcut_geodesic CGAL::CGAL)
  target_compile_definitions(bench_geodesic PRIVATE HCUT_SHARED_MODELS_DIR="${HCUT_SHARED_MODELS_DIR}"
                                                    HCUT_SHARED_REGRESSIONS_DIR="${HCUT_SHARED_REGRESSIONS_DIR}")
endif()
