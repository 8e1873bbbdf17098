# quadtwist — the Python module `quadtwist` (docs/python.md; docs/python.md).
# Built into <build>/python/ (PYTHONPATH=<build>/python), installed into
# <prefix>/${QUADTWIST_PYTHON_INSTALL_DIR}, tested by pytest under CTest (tests/python).
if(NOT quadtwist_python_found)
  message(FATAL_ERROR "QUADTWIST_PYTHON is ON but ${quadtwist_python_why}; "
                      "set QUADTWIST_PYTHON_EXECUTABLE or QUADTWIST_PYTHON=OFF")
endif()
message(STATUS "quadtwist: Python module for ${QUADTWIST_PYTHON_EXECUTABLE} "
               "(pybind11 ${pybind11_VERSION})")

# The module links the library itself: it is built position-independent (CMakeLists.txt).
# NO_EXTRAS: no LTO or stripping (the library it links is built without LTO).
pybind11_add_module(quadtwist_python MODULE NO_EXTRAS module.cpp convert.cpp runs.cpp studies.cpp
                    controller.cpp)
set_target_properties(quadtwist_python PROPERTIES
  OUTPUT_NAME quadtwist
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
find_package(Threads REQUIRED)
target_link_libraries(quadtwist_python PRIVATE quadtwist yaml-cpp Threads::Threads quadtwist_warnings)
# The static library's symbols stay inside the module.
target_link_options(quadtwist_python PRIVATE -Wl,--exclude-libs,ALL)

set(QUADTWIST_PYTHON_INSTALL_DIR "lib/python3/dist-packages"
    CACHE STRING "Where `cmake --install` puts the Python module, relative to the prefix")
install(TARGETS quadtwist_python LIBRARY DESTINATION ${QUADTWIST_PYTHON_INSTALL_DIR}
        COMPONENT python)

if(QUADTWIST_BUILD_TESTS)
  # pytest exits 5 when it collects no test: CTest counts any non-zero exit as a failure.
  add_test(NAME python.bindings
           COMMAND ${QUADTWIST_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/tests/python)
  set(quadtwist_python_env "PYTHONDONTWRITEBYTECODE=1")
  if(QUADTWIST_SANITIZE)
    # The interpreter is not sanitized: preload the runtimes; Python itself "leaks" at exit.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE quadtwist_asan OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so
                    OUTPUT_VARIABLE quadtwist_ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND quadtwist_python_env "LD_PRELOAD=${quadtwist_asan}:${quadtwist_ubsan}"
         "ASAN_OPTIONS=detect_leaks=0")
  endif()
  set_tests_properties(python.bindings PROPERTIES
    TIMEOUT 600
    ENVIRONMENT "${quadtwist_python_env};PYTHONPATH=${PROJECT_BINARY_DIR}/python;QUADTWIST_CLI=$<TARGET_FILE:quadtwist_cli>;QUADTWIST_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # The installed module imports and runs (the python component into a temporary prefix).
  add_test(NAME python.install
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DPREFIX=${PROJECT_BINARY_DIR}/python-install-test
                   -DPYTHON=${QUADTWIST_PYTHON_EXECUTABLE}
                   -DMODULE_DIR=${QUADTWIST_PYTHON_INSTALL_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/test_install.cmake)
  set_tests_properties(python.install PROPERTIES TIMEOUT 120 ENVIRONMENT "${quadtwist_python_env}")
endif()
