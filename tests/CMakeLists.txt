# Tests mirror the sources: tests/<concept>/*_test.cpp. Every file found is one gtest
# executable's source; CTest discovers each TEST as its own case.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE QUADTWIST_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(quadtwist_tests ${QUADTWIST_TEST_SOURCES})
# tests/math/lanes_test.cpp: SLEEF's vector forms at each width, each file built for its
# instruction set and called only where the CPU has it.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  target_sources(quadtwist_tests PRIVATE math/lanes_isa.cpp math/lanes_isa_sse2.cpp
                                         math/lanes_isa_avx.cpp math/lanes_isa_avx512.cpp)
  set_source_files_properties(math/lanes_isa_avx.cpp PROPERTIES COMPILE_OPTIONS "-mavx")
  # GCC 12 warns inside its own avx512fintrin.h (_mm512_undefined_pd, GCC bug 105593).
  set_source_files_properties(math/lanes_isa_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-Wno-uninitialized")
else()
  list(FILTER QUADTWIST_TEST_SOURCES EXCLUDE REGEX "/math/lanes_test.cpp$")
  set_property(TARGET quadtwist_tests PROPERTY SOURCES ${QUADTWIST_TEST_SOURCES})
endif()
target_include_directories(quadtwist_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quadtwist_tests PRIVATE quadtwist GTest::gtest GTest::gtest_main quadtwist_warnings)
target_compile_definitions(quadtwist_tests PRIVATE
  QUADTWIST_BIN="$<TARGET_FILE:quadtwist_cli>"
  QUADTWIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  QUADTWIST_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
quadtwist_pgo_kind(quadtwist_test_build_kind)  # what `--version` must name (cmake/pgo.cmake)
target_compile_definitions(quadtwist_tests PRIVATE
  QUADTWIST_TEST_BUILD_KIND="${quadtwist_test_build_kind}")
add_dependencies(quadtwist_tests quadtwist_cli)
if(TARGET quadtwist_mpi)  # the MPI module (app/mpi_plugin.hpp)
  target_compile_definitions(quadtwist_tests PRIVATE
    QUADTWIST_MPI_PLUGIN="$<TARGET_FILE:quadtwist_mpi>")
endif()
gtest_discover_tests(quadtwist_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Cross-check against an independent implementation of the documented definitions in plain
# Python (written from docs/ alone, not from the C++): every logged row of ~130 scenarios,
# to 1e-6.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME crosscheck.independent_spec_reference
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/crosscheck/crosscheck.py
                 --quadtwist $<TARGET_FILE:quadtwist_cli> --quick)
set_tests_properties(crosscheck.independent_spec_reference PROPERTIES TIMEOUT 900)

# The project's math against MPFR (docs/determinism.md): ≤ 1 ulp on 10^6 arguments per function.
find_path(QUADTWIST_MPFR_INCLUDE_DIR mpfr.h)
find_library(QUADTWIST_MPFR_LIBRARY mpfr)
find_library(QUADTWIST_GMP_LIBRARY gmp)
if(QUADTWIST_MPFR_INCLUDE_DIR AND QUADTWIST_MPFR_LIBRARY AND QUADTWIST_GMP_LIBRARY)
  add_executable(quadtwist_math_ulp math/mpfr_ulp.cpp)
  target_include_directories(quadtwist_math_ulp PRIVATE ${QUADTWIST_MPFR_INCLUDE_DIR})
  target_link_libraries(quadtwist_math_ulp PRIVATE quadtwist ${QUADTWIST_MPFR_LIBRARY}
                                                   ${QUADTWIST_GMP_LIBRARY} quadtwist_warnings)
  add_test(NAME math.mpfr_ulp COMMAND quadtwist_math_ulp 1000000)
  set_tests_properties(math.mpfr_ulp PROPERTIES TIMEOUT 900)
else()
  message(WARNING "MPFR not found (Debian libmpfr-dev): the math.mpfr_ulp test is left out")
endif()

# No object of the simulation path references a libm transcendental function: they all go
# through include/quadtwist/math/ (docs/determinism.md).
add_test(NAME math.no_libm_symbols
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/math/no_libm_symbols.sh ${PROJECT_BINARY_DIR})

# Runs, a comparison and a campaign give the same bytes with glibc's CPU dispatch masked.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  add_test(NAME math.masked_dispatch
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/math/masked_dispatch.sh
                   $<TARGET_FILE:quadtwist_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(math.masked_dispatch PROPERTIES TIMEOUT 600)
endif()

# The AVX2 lane kernel exports its factory only (docs/performance.md#lanes).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  add_test(NAME batch.kernel_symbols
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch/kernel_symbols.sh ${PROJECT_BINARY_DIR})
endif()

# The CLI's run path has no empty or relative entry (the loader would search the current folder).
find_program(QUADTWIST_READELF readelf)
if(QUADTWIST_READELF)
  add_test(NAME cli.run_path
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_path.sh $<TARGET_FILE:quadtwist_cli>)
endif()

# QUADTWIST_PGO refuses an unknown value and a profile-guided build without a profile.
add_test(NAME cmake.pgo_options
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake/pgo_options.sh ${PROJECT_SOURCE_DIR})

# The docs stand on their own: every link in README.md and docs/ resolves inside the
# repository, and no doc, --help text or generated report.md refers to the spec.
add_test(NAME docs.links
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_links.py
                 --root ${PROJECT_SOURCE_DIR} --quadtwist $<TARGET_FILE:quadtwist_cli>)
set_tests_properties(docs.links PROPERTIES TIMEOUT 300)

# report.html in headless Chromium (tests/html/browser.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/html/browser.cmake)
