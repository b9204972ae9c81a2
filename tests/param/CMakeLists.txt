hcut_add_test(test_param
  SOURCES test_stretch.cpp test_boundary_map.cpp test_mean_value.cpp test_stretch_minimizing.cpp
          test_obj_roundtrip.cpp test_linear_backends.cpp test_multigrid.cpp test_sliding_boundary.cpp
          test_stretch_descent.cpp test_screened_solves.cpp test_disk_tables.cpp
  LIBS hcut_param
  LABELS param)

# End to end through the cut module (geodesic -> cut -> cut_open -> parameterization).
hcut_add_test(test_param_end_to_end
  SOURCES test_param_end_to_end.cpp
  LIBS hcut_param hcut_cut
  LABELS param)

# The iterative backends against the direct one on the disks of every shared model.
hcut_add_test(test_param_backends
  SOURCES test_backends_shared_models.cpp
  LIBS hcut_param hcut_pipeline
  LABELS param
  SLOW BackendsOnSharedModels.MultigridMapsAreTheDirectSolversMaps)
