# The Python module hcut (pybind11 + numpy, Debian's python3): build/python/hcut.cpython-*.so.
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "HCUT_BUILD_PYTHON is ON but pybind11 was not found: install pybind11-dev, python3-dev "
                      "and python3-numpy (scripts/install-deps.sh), or configure with -DHCUT_BUILD_PYTHON=OFF")
endif()
file(GLOB python_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# No link-time optimization (pybind11 adds it unless the project sets this): the engine is not
# built with it, and the module links faster.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(hcut_python MODULE ${python_srcs})
set_target_properties(hcut_python PROPERTIES OUTPUT_NAME hcut LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(hcut_python PRIVATE hcut_pipeline hcut_version)
