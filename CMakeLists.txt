cmake_minimum_required(VERSION 3.22)
project(hcut VERSION 0.1.0 LANGUAGES C CXX)

# ---- Build settings -------------------------------------------------------------------------
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The engine's static modules also go into the shared libhcut and the Python module.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)
# Executables land at the top of the build tree: build/hcut, build/hcut-view (the CLI contract).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

option(HCUT_BUILD_VIEWER "Build the hcut-view viewer (GLFW, Dear ImGui, OpenGL 3.3)" ON)
option(HCUT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HCUT_BUILD_BENCH "Build the benchmarks (need CGAL)" ON)
option(HCUT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HCUT_TSAN "Build with ThreadSanitizer" OFF)
option(HCUT_FUZZ "Build libFuzzer targets (needs clang)" OFF)
# The Python module needs Debian's python3-dev, pybind11-dev and python3-numpy. The TSan and fuzz
# builds leave it out (an instrumented extension needs its sanitizer runtime loaded first); the
# ASan+UBSan build keeps it, and its pytest run preloads the runtimes (tests/python).
if(HCUT_TSAN OR HCUT_FUZZ)
  set(hcut_python_default OFF)
else()
  set(hcut_python_default ON)
endif()
option(HCUT_BUILD_PYTHON "Build the Python module hcut (pybind11, numpy)" ${hcut_python_default})

add_compile_options(-Wall -Wextra -Wshadow)
# CI's Release build turns warnings into errors (scripts/run-tests.sh), so none creep in.
option(HCUT_WERROR "Treat compiler warnings as errors" OFF)
if(HCUT_WERROR)
  add_compile_options(-Werror)
endif()
if(HCUT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HCUT_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(HCUT_FUZZ)
  # libFuzzer targets (tests/fuzz, clang only): coverage-instrument the engine, with ASan + UBSan.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- Dependencies (Debian 12 packages; see scripts/install-deps.sh) -------------------------
find_package(OpenMesh REQUIRED CONFIG)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(Eigen3 REQUIRED CONFIG)
find_package(Threads REQUIRED)

# Where the shared test models live (tests skip with a message when the folder is absent).
set(HCUT_SHARED_MODELS_DIR "${CMAKE_SOURCE_DIR}/../shared/models" CACHE PATH "Shared test models")
# Inputs that once broke or slowed hcut (the tests keep them; skipped with a message when absent).
set(HCUT_SHARED_REGRESSIONS_DIR "${CMAKE_SOURCE_DIR}/../shared/regressions" CACHE PATH "Shared regression inputs")

# ---- The engine: one static library per module, no OpenGL or ImGui in any of them -----------
# Each module's sources are src/<module>/*.cpp; a module with no sources yet is header-only.
function(hcut_add_module name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  if(srcs)
    add_library(hcut_${name} STATIC ${srcs})
    target_include_directories(hcut_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
    target_link_libraries(hcut_${name} PUBLIC ${ARG_DEPS})
  else()
    add_library(hcut_${name} INTERFACE)
    target_include_directories(hcut_${name} INTERFACE ${CMAKE_SOURCE_DIR}/src)
    target_link_libraries(hcut_${name} INTERFACE ${ARG_DEPS})
  endif()
endfunction()

hcut_add_module(mesh DEPS OpenMeshCore tinyobjloader::tinyobjloader)
target_compile_definitions(hcut_mesh PUBLIC _USE_MATH_DEFINES)
hcut_add_module(geodesic DEPS hcut_mesh)
hcut_add_module(cut DEPS hcut_geodesic)
hcut_add_module(param DEPS hcut_mesh Eigen3::Eigen Threads::Threads)
# UMFPACK (SuiteSparse, libsuitesparse-dev) for the parameterization's linear solver, when present.
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse)
find_library(UMFPACK_LIBRARY umfpack)
if(UMFPACK_INCLUDE_DIR AND UMFPACK_LIBRARY)
  target_include_directories(hcut_param PUBLIC ${UMFPACK_INCLUDE_DIR})
  target_link_libraries(hcut_param PUBLIC ${UMFPACK_LIBRARY})
  target_compile_definitions(hcut_param PRIVATE HCUT_HAVE_UMFPACK)
  message(STATUS "hcut: parameterization with the UMFPACK backend (${UMFPACK_LIBRARY})")
else()
  message(STATUS "hcut: UMFPACK not found (libsuitesparse-dev): the parameterization uses Eigen's SparseLU only")
endif()
hcut_add_module(pipeline DEPS hcut_cut hcut_param Threads::Threads)

# HCUT_VERSION (from project()) for `hcut --version`, `hcut-view --version` and hcut.__version__.
configure_file(${CMAKE_SOURCE_DIR}/src/hcut_version.h.in ${CMAKE_BINARY_DIR}/generated/hcut_version.h @ONLY)
add_library(hcut_version INTERFACE)
target_include_directories(hcut_version INTERFACE $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>)

# The whole engine as one shared library for other C++ projects: installed with its headers and a
# CMake package, find_package(hcut CONFIG) gives hcut::hcut (cmake/install.cmake). The programs and
# tests in this tree link the static modules.
set(hcut_engine_modules hcut_mesh hcut_geodesic hcut_cut hcut_param hcut_pipeline)
add_library(hcut_engine SHARED ${CMAKE_SOURCE_DIR}/src/hcut_version.cpp)
foreach(module ${hcut_engine_modules})
  target_sources(hcut_engine PRIVATE $<TARGET_OBJECTS:${module}>)
  add_dependencies(hcut_engine ${module})
endforeach()
# The modules' own dependencies (tinyobjloader, UMFPACK when found, ...) come with them; their
# objects are already in, so nothing is taken from the archives twice.
target_link_libraries(hcut_engine PRIVATE ${hcut_engine_modules} PUBLIC OpenMeshCore)
target_compile_definitions(hcut_engine PUBLIC _USE_MATH_DEFINES)
target_include_directories(hcut_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src> $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hcut> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(hcut_engine PROPERTIES OUTPUT_NAME hcut EXPORT_NAME hcut
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
add_library(hcut::hcut ALIAS hcut_engine)

# ---- Programs ---------------------------------------------------------------------------------
add_subdirectory(src/cli)
if(HCUT_BUILD_VIEWER AND EXISTS ${CMAKE_SOURCE_DIR}/src/viewer/CMakeLists.txt)
  add_subdirectory(src/viewer)
endif()
if(HCUT_BUILD_PYTHON)
  # Debian's python3, where python3-numpy and pybind11-dev belong (not a pyenv or venv earlier on PATH).
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The python3 the module is built for")
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  # Where Debian's python3 looks: /usr/lib/python3/dist-packages for the system's own packages,
  # <prefix>/lib/python3.X/dist-packages elsewhere (/usr/local/lib/python3.X/dist-packages).
  if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(hcut_python_dir lib/python3/dist-packages)
  else()
    set(hcut_python_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
  endif()
  set(HCUT_PYTHON_INSTALL_DIR ${hcut_python_dir} CACHE STRING
      "Where cmake --install puts the Python module, relative to the prefix")
  add_subdirectory(src/python)
endif()

# ---- Install and the Debian package (cmake --install, cpack) -----------------------------------
include(${CMAKE_SOURCE_DIR}/cmake/install.cmake)

# ---- Tests and benchmarks -------------------------------------------------------------------
if(HCUT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HCUT_FUZZ AND NOT HCUT_BUILD_TESTS)
  add_subdirectory(tests/fuzz)  # with the tests on, tests/CMakeLists.txt adds it
endif()
