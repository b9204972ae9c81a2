# hcut: the command-line tool, one file per subcommand (cmd_*.cpp), all thin layers over the engine.
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hcut ${cli_srcs})
# zlib (zlib1g-dev): the deflate and CRCs of hcut gim's 16-bit PNG.
find_package(ZLIB REQUIRED)
target_link_libraries(hcut PRIVATE hcut_pipeline hcut_version ZLIB::ZLIB)
