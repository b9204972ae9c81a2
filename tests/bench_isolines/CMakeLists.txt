# bench_isolines: how far the viewer's isolines (vertex distances interpolated linearly, as the
# shader draws them) lie from the exact ones (crossings solved on the windows), in pixels of a 4x
# supersampled picture (a measurement, not a test: built with HCUT_BUILD_BENCH).
if(HCUT_BUILD_BENCH)
  add_executable(bench_isolines bench_isolines.cpp)
  target_link_libraries(bench_isolines PRIVATE hcut_geodesic)
endif()
