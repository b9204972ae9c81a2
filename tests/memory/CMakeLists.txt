# What the entry points allocate, counted by a replaced global operator new (its own executable,
# so the counting allocator stays out of the other tests): no copy of the input mesh or triangles.
hcut_add_test(test_memory
  SOURCES test_input_copies.cpp heap_counter.cpp
  LIBS hcut_pipeline
  LABELS memory)
