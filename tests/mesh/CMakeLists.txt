hcut_add_test(test_mesh
  SOURCES test_loaders.cpp test_validation.cpp test_topology.cpp test_shapes.cpp test_genus_surface.cpp
          test_save.cpp test_shared_models.cpp test_mesh_from_triangles.cpp
          test_mesh_connectivity.cpp test_atomic_file.cpp test_halfedge_builder.cpp
  LIBS hcut_mesh GTest::gmock
  LABELS mesh)
