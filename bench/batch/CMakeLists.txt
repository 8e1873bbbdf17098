# The batched flight kernel prototype (docs/performance.md#a-batched-kernel-measured); not part of
# the library or the CLI. Needs xsimd 8 (Debian libxsimd-dev) and an x86-64 target.
#   quadtwist_batch        the kernel: batch_flights.cpp (project flags, the library) and one file
#                          per ISA, each with its -m flag and -ffp-contract=off (no FMA contraction)
#   quadtwist_batch_bench  Google Benchmark: 16 flights one after another vs in lanes
#   quadtwist_batch_test   GoogleTest: scalar-math lanes == simulate bit for bit, xsimd lanes close
find_package(xsimd 8 QUIET CONFIG)
if(NOT xsimd_FOUND OR NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  message(STATUS "quadtwist: bench/batch skipped (needs xsimd 8 and x86-64)")
  return()
endif()

add_library(quadtwist_batch STATIC batch_flights.cpp batch_sse2.cpp batch_avx2.cpp batch_avx512.cpp)
target_link_libraries(quadtwist_batch PUBLIC quadtwist PRIVATE quadtwist_warnings)
# The headers only: Debian's xsimd target also names xtl, which the kernel does not use.
target_include_directories(quadtwist_batch SYSTEM PRIVATE ${xsimd_INCLUDE_DIRS})
target_compile_options(quadtwist_batch PRIVATE -Werror)
set_source_files_properties(batch_sse2.cpp PROPERTIES COMPILE_OPTIONS "-msse2;-ffp-contract=off")
set_source_files_properties(batch_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
set_source_files_properties(batch_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-ffp-contract=off;-Wno-maybe-uninitialized;-Wno-uninitialized")
# -Wno-(maybe-)uninitialized: GCC 12 warns inside its own avx512fintrin.h (_mm512_undefined_pd, GCC bug 105593).

add_executable(quadtwist_batch_bench batch_bench.cpp)
target_link_libraries(quadtwist_batch_bench PRIVATE quadtwist_batch benchmark::benchmark
                                                    quadtwist_warnings)
target_compile_options(quadtwist_batch_bench PRIVATE -Werror)

if(QUADTWIST_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(quadtwist_batch_test batch_test.cpp)
  target_link_libraries(quadtwist_batch_test PRIVATE quadtwist_batch GTest::gtest GTest::gtest_main
                                                     quadtwist_warnings)
  target_compile_options(quadtwist_batch_test PRIVATE -Werror)
  gtest_discover_tests(quadtwist_batch_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
endif()
