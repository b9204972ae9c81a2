# End-to-end tests of the hcut command line against the contract (../shared/NOTES.md §2).
hcut_add_test(test_cli SOURCES test_cli_cut.cpp test_cli_cut_trees.cpp test_cli_bench.cpp LIBS Threads::Threads LABELS e2e)
add_dependencies(test_cli hcut)
