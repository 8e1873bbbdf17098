# Profile-guided optimisation of the library and the CLI (docs/performance.md#pgo).
#   QUADTWIST_PGO=generate  builds them instrumented: each run adds its counts to QUADTWIST_PGO_DIR;
#   QUADTWIST_PGO=use       builds them with those counts;
#   QUADTWIST_PGO=OFF       (the default of a bare `cmake --preset release`) neither.
# scripts/pgo.sh does the three steps (instrumented build, scripts/pgo-train.sh, the use build).
# The counts steer inlining, code layout and branch order only: no floating-point operation is
# added, removed or reordered, so every output is bit for bit that of a build without them.
set(QUADTWIST_PGO "OFF" CACHE STRING "Profile-guided optimisation: OFF, generate or use")
set_property(CACHE QUADTWIST_PGO PROPERTY STRINGS OFF generate use)
set(QUADTWIST_PGO_DIR "${PROJECT_SOURCE_DIR}/build/pgo-profile" CACHE PATH
  "Where QUADTWIST_PGO=generate writes the counts and QUADTWIST_PGO=use reads them")

if(NOT QUADTWIST_PGO MATCHES "^(OFF|generate|use)$")
  message(FATAL_ERROR "QUADTWIST_PGO=${QUADTWIST_PGO}: not one of OFF, generate, use")
endif()
if(QUADTWIST_PGO STREQUAL "use")
  file(GLOB_RECURSE quadtwist_pgo_counts "${QUADTWIST_PGO_DIR}/*.gcda")
  if(NOT quadtwist_pgo_counts OR NOT EXISTS ${QUADTWIST_PGO_DIR}/stamp)
    message(FATAL_ERROR "QUADTWIST_PGO=use: no profile (*.gcda) in ${QUADTWIST_PGO_DIR}; "
      "make one with `bash scripts/pgo.sh`, or configure with -DQUADTWIST_PGO=OFF")
  endif()
  # The counts are named by the object's path below the build folder: a profile of another
  # layout would be skipped without a word (-Wno-missing-profile), so check the sample loop's.
  set(quadtwist_pgo_probe "CMakeFiles#quadtwist.dir#src#sim#simulator.cpp.gcda")
  if(NOT EXISTS "${QUADTWIST_PGO_DIR}/${quadtwist_pgo_probe}")
    message(FATAL_ERROR "QUADTWIST_PGO=use: ${QUADTWIST_PGO_DIR} has no ${quadtwist_pgo_probe}, "
      "so it is not a profile of this project's build; make one with `bash scripts/pgo.sh`")
  endif()
endif()

# The counts of an object are found by its path below the build folder (the instrumented and
# the optimised build live in different folders), hence -fprofile-prefix-path.
function(quadtwist_pgo target)
  if(QUADTWIST_PGO STREQUAL "generate")
    target_compile_options(${target} PRIVATE -fprofile-generate=${QUADTWIST_PGO_DIR}
      -fprofile-update=atomic -fprofile-prefix-path=${PROJECT_BINARY_DIR})
    target_link_options(${target} PUBLIC -fprofile-generate)  # every executable linking it
  elseif(QUADTWIST_PGO STREQUAL "use")
    # Code the training does not reach is optimised as without a profile (partial training);
    # a source edited since the training keeps its other functions' counts (coverage mismatch).
    target_compile_options(${target} PRIVATE -fprofile-use=${QUADTWIST_PGO_DIR}
      -fprofile-prefix-path=${PROJECT_BINARY_DIR} -fprofile-partial-training
      -Wno-missing-profile -Wno-coverage-mismatch)
    # A new profile (scripts/pgo.sh writes the stamp last) rebuilds the target's objects.
    get_target_property(sources ${target} SOURCES)
    set_property(SOURCE ${sources} TARGET_DIRECTORY ${target} APPEND PROPERTY OBJECT_DEPENDS
      ${QUADTWIST_PGO_DIR}/stamp)
  endif()
endfunction()

# The build's kind in words: "plain", "instrumented" or "profile-guided".
function(quadtwist_pgo_kind out)
  if(QUADTWIST_PGO STREQUAL "generate")
    set(${out} "instrumented" PARENT_SCOPE)
  elseif(QUADTWIST_PGO STREQUAL "use")
    set(${out} "profile-guided" PARENT_SCOPE)
  else()
    set(${out} "plain" PARENT_SCOPE)
  endif()
endfunction()
