# libFuzzer targets (issue 8): one per loader format, one for the whole pipeline on small meshes and
# one comparing the two exact geodesic engines.
# Built only with -DHCUT_FUZZ=ON and clang (CC=clang CXX=clang++); the top-level CMakeLists adds
# -fsanitize=fuzzer-no-link,address,undefined to every target then, so the engine is instrumented.
# Run them with scripts/run-fuzz.sh.
if(NOT HCUT_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HCUT_FUZZ needs clang (configure with CC=clang CXX=clang++)")
endif()

function(hcut_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;DEFS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests/reliability)
  target_compile_definitions(${name} PRIVATE ${ARG_DEFS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# name, extension, structured mode (fuzz_load.cpp)
foreach(spec "obj;obj;0" "off;off;0" "ply_ascii;ply;0" "ply_binary;ply;1" "stl_ascii;stl;0" "stl_binary;stl;2")
  list(GET spec 0 name)
  list(GET spec 1 ext)
  list(GET spec 2 mode)
  hcut_add_fuzzer(fuzz_load_${name} SOURCES fuzz_load.cpp LIBS hcut_mesh
                  DEFS HCUT_FUZZ_EXT="${ext}" HCUT_FUZZ_STRUCTURED=${mode})
endforeach()
hcut_add_fuzzer(fuzz_pipeline SOURCES fuzz_pipeline.cpp LIBS hcut_pipeline)
hcut_add_fuzzer(fuzz_geodesic SOURCES fuzz_geodesic.cpp LIBS hcut_geodesic)

add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE hcut_mesh)
