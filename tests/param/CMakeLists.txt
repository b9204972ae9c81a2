hcut_add_test(test_param
  SOURCES test_stretch.cpp test_boundary_map.cpp test_mean_value.cpp test_stretch_minimizing.cpp
          test_obj_roundtrip.cpp
  LIBS hcut_param
  LABELS param)
