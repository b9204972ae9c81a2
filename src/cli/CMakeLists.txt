# hcut: the command-line tool, one file per subcommand (cmd_*.cpp), all thin layers over the engine.
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hcut ${cli_srcs})
target_link_libraries(hcut PRIVATE hcut_pipeline hcut_version)
