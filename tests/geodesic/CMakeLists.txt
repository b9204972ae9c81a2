find_package(CGAL REQUIRED)
hcut_add_test(test_geodesic
  SOURCES test_geodesic_vs_cgal.cpp test_exact_geodesic.cpp test_geodesic_queries.cpp
          test_approximate_geodesic.cpp test_bucket_queue.cpp
          test_outlier_cost.cpp test_linear_isolines.cpp test_engine_pieces.cpp
  LIBS hcut_geodesic CGAL::CGAL
  LABELS geodesic)
