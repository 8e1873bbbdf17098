# SLEEF, the project's math (docs/determinism.md): Debian's libsleef-dev ships sleef.h, the
# library and a pkg-config file, no CMake package. quadtwist::sleef is the imported target; the
# installed package's config includes this file too (installed as quadtwistSleef.cmake).
if(NOT TARGET quadtwist::sleef)
  find_path(QUADTWIST_SLEEF_INCLUDE_DIR sleef.h)
  find_library(QUADTWIST_SLEEF_LIBRARY sleef)
  if(NOT QUADTWIST_SLEEF_INCLUDE_DIR OR NOT QUADTWIST_SLEEF_LIBRARY)
    message(FATAL_ERROR "quadtwist needs SLEEF (sleef.h and libsleef): install Debian's "
                        "libsleef-dev (bash scripts/setup.sh does)")
  endif()
  add_library(quadtwist::sleef INTERFACE IMPORTED)
  set_target_properties(quadtwist::sleef PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${QUADTWIST_SLEEF_INCLUDE_DIR}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${QUADTWIST_SLEEF_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${QUADTWIST_SLEEF_LIBRARY}")
endif()
