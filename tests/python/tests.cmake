# Python host tests: tools/python/fillerpack.py (ctypes) against the shared library, with the system
# interpreter's standard library only (numpy is used when importable). Skipped when no python3 is found.
find_program(FPK_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FPK_PYTHON)
  find_program(FPK_PYTHON NAMES python3 python)
endif()
if(FPK_PYTHON)
  add_test(NAME host_python COMMAND ${FPK_PYTHON} -m unittest -v test_host
           WORKING_DIRECTORY ${CMAKE_CURRENT_LIST_DIR})
  set_tests_properties(host_python PROPERTIES
    TIMEOUT 600
    ENVIRONMENT "FILLERPACK_LIB=$<TARGET_FILE:fillerpack>;PYTHONPATH=${PROJECT_SOURCE_DIR}/tools/python;FPK_HOSTS_HASH=${PROJECT_SOURCE_DIR}/tests/golden/hosts_100steps.hash;FPK_HOSTS_SCENE=${PROJECT_SOURCE_DIR}/tests/data/hosts.scene;FPK_BLEND_SCENE=${PROJECT_SOURCE_DIR}/tests/data/blend.scene;PYTHONDONTWRITEBYTECODE=1")
  if(FPK_SANITIZE)
    # The interpreter is not sanitized: preload the ASan runtime; Python's own allocations are not ours to leak-check.
    # libstdc++ is preloaded too, or ASan cannot intercept __cxa_throw in the library's exceptions.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE FPK_LIBASAN OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE FPK_LIBSTDCXX OUTPUT_STRIP_TRAILING_WHITESPACE)
    set_property(TEST host_python APPEND PROPERTY ENVIRONMENT "LD_PRELOAD=${FPK_LIBASAN}:${FPK_LIBSTDCXX};ASAN_OPTIONS=detect_leaks=0")
  endif()
else()
  message(STATUS "fillerpack: no python3 found, the host_python test is not added")
endif()
