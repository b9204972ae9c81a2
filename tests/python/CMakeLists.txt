# The Python module's pytest suite, as one ctest test (needs Debian's python3-pytest).
if(TARGET hcut_python)
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -v -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.pytest PROPERTIES LABELS "python;slow"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;HCUT_CLI=$<TARGET_FILE:hcut>;HCUT_SHARED_MODELS_DIR=${HCUT_SHARED_MODELS_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
