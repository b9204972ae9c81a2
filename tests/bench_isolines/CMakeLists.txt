# bench_isolines: how far the viewer's isolines (vertex distances interpolated linearly, as the
# shader draws them) lie from the exact ones (crossings solved on the windows), in pixels of a 4x
# supersampled picture (a measurement, not a test: built with HCUT_BUILD_BENCH).
if(HCUT_BUILD_BENCH)
  add_executable(bench_isolines bench_isolines.cpp)
  target_link_libraries(bench_isolines PRIVATE hcut_geodesic)
  # The UV views' isolines too when the viewer is built (its mapping and scene data, GL-free).
  if(TARGET hcut_viewer_jobs)
    target_link_libraries(bench_isolines PRIVATE hcut_viewer_jobs)
    target_compile_definitions(bench_isolines PRIVATE HCUT_BENCH_UV=1)
  else()
    target_compile_definitions(bench_isolines PRIVATE HCUT_BENCH_UV=0)
  endif()
endif()
