# The geodesic engine's own tests (no CGAL), and the ones that compare it with CGAL's
# Surface_mesh_shortest_path, the independent exact reference (test_geodesic_vs_cgal, CGAL only).
hcut_add_test(test_geodesic
  SOURCES test_exact_geodesic.cpp test_geodesic_queries.cpp test_approximate_geodesic.cpp
          test_bucket_queue.cpp test_linear_isolines.cpp test_engine_pieces.cpp test_edge_summary.cpp test_memory_budget.cpp
          test_isolines_without_field.cpp test_wavefront_distances.cpp
  LIBS hcut_geodesic
  LABELS geodesic
  SLOW IsolinesWithoutField.SharedModelsMatchTheWholeField WavefrontDistances.SharedModels)

find_package(CGAL QUIET)
if(NOT CGAL_FOUND)
  message(STATUS "CGAL not found: the geodesic tests against CGAL (test_geodesic_vs_cgal) are disabled")
  return()
endif()
hcut_add_test(test_geodesic_vs_cgal
  SOURCES test_geodesic_vs_cgal.cpp test_geodesic_queries_vs_cgal.cpp test_outlier_cost.cpp
          test_wavefront_vs_cgal.cpp
  LIBS hcut_geodesic CGAL::CGAL
  LABELS geodesic cgal
  SLOW GeodesicVsCgal.SharedModels GeodesicVsCgal.GenusSurface GeodesicQueries.PointDistanceAgainstCgal
       WavefrontVsCgal.SharedModels)
