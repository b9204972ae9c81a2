# Installing and packaging: cmake --install into a temporary prefix with a consumer project built
# against it, and the .deb's control file and contents. Both need the whole tree built first.
find_program(HCUT_BASH bash REQUIRED)
if(TARGET hcut_python)
  set(hcut_test_python ${Python3_EXECUTABLE})
else()
  set(hcut_test_python /usr/bin/python3)
endif()
# Not in the sanitizer build: its package would need the sanitizer runtimes preloaded into every
# program that loads the library (the Release build tests what is shipped).
if(TARGET hcut_python AND NOT HCUT_SANITIZE)
  add_test(NAME install.consumer_project
           COMMAND ${HCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                   ${PROJECT_VERSION} ${hcut_test_python})
  add_test(NAME install.debian_package
           COMMAND ${HCUT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/test_deb.sh ${CMAKE_BINARY_DIR} ${PROJECT_VERSION}
                   ${hcut_test_python})
  set_tests_properties(install.consumer_project install.debian_package PROPERTIES LABELS "install;slow")
endif()
