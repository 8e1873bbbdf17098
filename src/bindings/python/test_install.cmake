# CTest python.install: `cmake --install --component python` into a fresh prefix, then the
# installed module (not the build tree's) imports and runs a short scenario.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
                        --component python
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
set(ENV{PYTHONPATH} "${PREFIX}/${MODULE_DIR}")
execute_process(
  COMMAND "${PYTHON}" -c
          "import quadtwist, os, sys\nassert os.path.dirname(quadtwist.__file__) == sys.argv[1], quadtwist.__file__\nr = quadtwist.run('paper-deadband', set=['duration=0.1'])\nassert r.status == 'ok' and len(r.timeseries['t']) == 100\nprint('installed module ok:', quadtwist.__file__)"
          "${PREFIX}/${MODULE_DIR}"
  RESULT_VARIABLE rc)
file(REMOVE_RECURSE "${PREFIX}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed module failed (${rc})")
endif()
