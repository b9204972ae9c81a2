# What `cmake --install` puts where, the CMake package other projects find, and the Debian package.
#   bin/hcut, bin/hcut-view                       the programs
#   lib/<multiarch>/libhcut.so.*                  the engine (hcut::hcut)
#   include/hcut/<module>/*.h, hcut_version.h     its headers (#include "pipeline/pipeline.h")
#   lib/<multiarch>/cmake/hcut/                   hcutConfig.cmake: find_package(hcut CONFIG)
#   lib/python3/dist-packages/hcut*.so            the Python module (Debian's python3 path)
#   share/applications, share/icons               hcut-view's .desktop file and icon
include(CMakePackageConfigHelpers)

install(TARGETS hcut RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET hcut-view)
  install(TARGETS hcut-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${CMAKE_SOURCE_DIR}/assets/hcut-view.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${CMAKE_SOURCE_DIR}/assets/hcut-view.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()

install(TARGETS hcut_engine EXPORT hcutTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hcut)
foreach(module mesh geodesic cut param pipeline)
  file(GLOB module_headers ${CMAKE_SOURCE_DIR}/src/${module}/*.h)
  install(FILES ${module_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hcut/${module})
endforeach()
install(FILES ${CMAKE_BINARY_DIR}/generated/hcut_version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hcut)

set(hcut_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/hcut)
install(EXPORT hcutTargets NAMESPACE hcut:: DESTINATION ${hcut_cmake_dir})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/hcutConfig.cmake.in
  ${CMAKE_BINARY_DIR}/hcutConfig.cmake INSTALL_DESTINATION ${hcut_cmake_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/hcutConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/hcutConfig.cmake ${CMAKE_BINARY_DIR}/hcutConfigVersion.cmake
        DESTINATION ${hcut_cmake_dir})

if(TARGET hcut_python)
  install(TARGETS hcut_python LIBRARY DESTINATION ${HCUT_PYTHON_INSTALL_DIR})
endif()

# cpack -G DEB (in the build folder): hcut_<version>_<arch>.deb. Its dependencies are the Debian
# runtime packages of the linked shared libraries (dpkg-shlibdeps), plus python3 and python3-numpy
# for the module.
set(CPACK_PACKAGE_NAME hcut)
set(CPACK_PACKAGE_VENDOR "hcut")
set(CPACK_PACKAGE_CONTACT "hcut developers <hcut@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Cuts closed high-genus meshes into disks and parameterizes them")
set(CPACK_PACKAGE_DESCRIPTION
    "hcut cuts closed and high-genus triangle meshes into topological disks (Gu et al. 2002 and the paths-crossing method) and parameterizes them (stretch-minimizing, square or circle). Contains the hcut command line tool, the hcut-view viewer, the engine library with its headers and CMake package, and the Python module.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)  # shlibs file and the ldconfig trigger for libhcut.so
if(TARGET hcut_python)
  # The module is built for one python3 minor version.
  math(EXPR hcut_next_minor "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${hcut_next_minor}), python3-numpy")
endif()
include(CPack)
