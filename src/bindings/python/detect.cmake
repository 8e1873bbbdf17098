# quadtwist — finds what the Python module (docs/python.md) needs, without failing the configure:
# a Python interpreter with numpy and its development headers, and pybind11 (Debian
# python3-dev, python3-numpy, pybind11-dev). Sets quadtwist_python_default (ON when all
# are there), quadtwist_python_found and quadtwist_python_why (what is missing, for the
# configure message).
#
# QUADTWIST_PYTHON_EXECUTABLE picks the interpreter; it defaults to Debian's
# /usr/bin/python3 when it exists (a `python3` first on PATH, e.g. pyenv's, may lack numpy).
if(EXISTS /usr/bin/python3)
  set(quadtwist_python_exe_default /usr/bin/python3)
else()
  find_program(quadtwist_python_found_exe NAMES python3 python)
  set(quadtwist_python_exe_default "${quadtwist_python_found_exe}")
endif()
set(QUADTWIST_PYTHON_EXECUTABLE "${quadtwist_python_exe_default}"
    CACHE FILEPATH "Python interpreter the quadtwist module is built for (needs numpy)")

set(quadtwist_python_default OFF)
set(quadtwist_python_why "")
set(quadtwist_python_found OFF)
if(NOT QUADTWIST_PYTHON_EXECUTABLE OR NOT EXISTS "${QUADTWIST_PYTHON_EXECUTABLE}")
  set(quadtwist_python_why "no Python interpreter")
else()
  # One query: numpy, the header directory, and a pip-installed pybind11 if any.
  execute_process(
    COMMAND "${QUADTWIST_PYTHON_EXECUTABLE}" -c
            "import sysconfig, numpy\nprint(sysconfig.get_paths()['include'])\ntry:\n    import pybind11; print(pybind11.get_cmake_dir())\nexcept ImportError:\n    print('')"
    RESULT_VARIABLE quadtwist_python_rc
    OUTPUT_VARIABLE quadtwist_python_out
    ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT quadtwist_python_rc EQUAL 0)
    set(quadtwist_python_why "${QUADTWIST_PYTHON_EXECUTABLE} cannot import numpy")
  else()
    string(REPLACE "\n" ";" quadtwist_python_out "${quadtwist_python_out};")
    list(GET quadtwist_python_out 0 quadtwist_python_include)
    list(GET quadtwist_python_out 1 quadtwist_python_pybind11_dir)
    if(NOT EXISTS "${quadtwist_python_include}/Python.h")
      set(quadtwist_python_why "no Python.h in ${quadtwist_python_include} (python3-dev)")
    else()
      # pybind11's classic finder (FindPythonLibsNew) uses PYTHON_EXECUTABLE; it is kept
      # apart from the Python3_* variables the tests' find_package(Python3) uses.
      set(PYTHON_EXECUTABLE "${QUADTWIST_PYTHON_EXECUTABLE}" CACHE FILEPATH
          "Python interpreter for pybind11 (set from QUADTWIST_PYTHON_EXECUTABLE)" FORCE)
      find_package(pybind11 2.6 CONFIG QUIET HINTS "${quadtwist_python_pybind11_dir}")
      if(pybind11_FOUND)
        set(quadtwist_python_found ON)
        set(quadtwist_python_default ON)
      else()
        set(quadtwist_python_why "pybind11 not found (pybind11-dev)")
      endif()
    endif()
  endif()
endif()
# A sanitized module loads only into a Python with the sanitizer runtimes preloaded (its
# tests do that): off by default there.
if(quadtwist_python_found AND QUADTWIST_SANITIZE)
  set(quadtwist_python_default OFF)
  set(quadtwist_python_why "off by default with QUADTWIST_SANITIZE; -DQUADTWIST_PYTHON=ON builds it")
endif()
