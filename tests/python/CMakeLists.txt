# The Python module's pytest suite, as one ctest test (needs Debian's python3-pytest).
if(TARGET hcut_python)
  set(hcut_pytest_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python;HCUT_CLI=$<TARGET_FILE:hcut>;HCUT_SHARED_MODELS_DIR=${HCUT_SHARED_MODELS_DIR};PYTHONDONTWRITEBYTECODE=1")
  if(HCUT_SANITIZE)
    # The sanitizer build's module runs inside Debian's uninstrumented python3: the sanitizer runtimes
    # are preloaded so that they come first. Leak checking is off (the interpreter keeps its own
    # objects to the end); every other ASan and UBSan error aborts the run.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE hcut_libasan
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE hcut_libubsan
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND hcut_pytest_env "LD_PRELOAD=${hcut_libasan} ${hcut_libubsan}"
         "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1" "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  endif()
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -v -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.pytest PROPERTIES LABELS "python;slow" ENVIRONMENT "${hcut_pytest_env}")
endif()
