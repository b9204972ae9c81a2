# End-to-end tests of the hcut command line against the contract (../shared/NOTES.md §2).
find_package(ZLIB REQUIRED)  # the variants test decodes hcut gim's PNG itself
hcut_add_test(test_cli SOURCES test_cli_info.cpp test_cli_cut.cpp test_cli_cut_trees.cpp test_cli_bench.cpp test_cli_variants.cpp test_cli_geodesic.cpp
              LIBS Threads::Threads ZLIB::ZLIB LABELS e2e
              SLOW CliVariants.GeometryImageIsA16BitPngAndAClosedRemeshOfTheInputsGenus
                   CliVariants.GeometryImagesOfTheSharedModelsAreWithinOnePercent
                   CliVariants.GeometryImagesAtTheOtherSourcesAreClosedAndWithinOnePercent)
add_dependencies(test_cli hcut)

# Every cut and map on the shared models (3 sources, both methods, square and circle) equals the
# reference fingerprint: changes that must not change results are held to it.
add_test(NAME cut_fingerprint
  COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/cut-fingerprint.py $<TARGET_FILE:hcut>
          --models ${HCUT_SHARED_MODELS_DIR} --out ${CMAKE_BINARY_DIR}/cut-fingerprint.tsv
          --compare ${CMAKE_CURRENT_SOURCE_DIR}/cut-fingerprint.tsv)
set_tests_properties(cut_fingerprint PROPERTIES LABELS "e2e;slow" SKIP_RETURN_CODE 77)
