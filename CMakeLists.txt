cmake_minimum_required(VERSION 3.25)
project(quadtwist VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUADTWIST_WERROR "Treat warnings as errors" OFF)
option(QUADTWIST_BUILD_TESTS "Build the tests" ON)
option(QUADTWIST_BUILD_BENCH "Build the benchmarks" ON)
option(QUADTWIST_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(QUADTWIST_FUZZ "Build the libFuzzer harnesses (tests/fuzz, needs clang++-15)" OFF)
include(cmake/pgo.cmake)  # QUADTWIST_PGO: profile-guided optimisation (docs/performance.md#pgo)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
# SIMD lanes of campaign flights (src/batch/, docs/performance.md#lanes): headers only.
find_package(xsimd 8 REQUIRED CONFIG)
# Tuning (docs/tuning.md): NLopt (Debian libnlopt-cxx-dev; nlopt.hpp wraps the C library).
find_package(NLopt REQUIRED CONFIG)
# The project's math (include/quadtwist/math/, docs/determinism.md): SLEEF's deterministic functions
# (Debian libsleef-dev), the same bits on every machine.
include(cmake/sleef.cmake)

add_library(quadtwist_warnings INTERFACE)
target_compile_options(quadtwist_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(QUADTWIST_WERROR)
  target_compile_options(quadtwist_warnings INTERFACE -Werror)
endif()
if(QUADTWIST_SANITIZE)
  target_compile_options(quadtwist_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(quadtwist_warnings INTERFACE -fsanitize=address,undefined)
endif()

add_library(quadtwist
  src/math/batched.cpp
  src/math/batched_avx.cpp
  src/reference/reference.cpp
  src/disturbance/disturbance.cpp
  src/control/attitude_command.cpp
  src/control/controller.cpp
  src/sim/simulator.cpp
  src/sim/time_inputs.cpp
  src/batch/lanes.cpp
  src/batch/kernel_default.cpp
  src/batch/kernel_avx2.cpp
  src/metrics/metrics.cpp
  src/control/theory.cpp
  src/io/scenario_io.cpp
  src/io/scenario_sections.cpp
  src/io/scenario_yaml.cpp
  src/io/scenario_print.cpp
  src/io/scenario_tree.cpp
  src/io/schema.cpp
  src/io/presets.cpp
  src/io/results.cpp
  src/io/series.cpp
  src/io/run_output.cpp
  src/plot/plot.cpp
  src/plot/plot_script.cpp
  src/plot/plot_layers.cpp
  src/metrics/windows.cpp
  src/io/scenario_layers.cpp
  src/io/scenario_plant.cpp
  src/random/streams.cpp
  src/wind/wind.cpp
  src/actuators/rotors.cpp
  src/sensors/sensors.cpp
  src/faults/faults.cpp
  src/io/scenario_faults.cpp
  src/io/scenario_requirements.cpp
  src/metrics/named.cpp
  src/requirements/parse.cpp
  src/requirements/robustness.cpp
  src/requirements/evaluate.cpp
  src/campaign/campaign.cpp
  src/campaign/draws.cpp
  src/campaign/flight.cpp
  src/campaign/sweep.cpp
  src/campaign/contenders.cpp
  src/tune/tune.cpp
  src/tune/read_parameters.cpp
  src/tune/parameters.cpp
  src/tune/optimize.cpp
  src/falsify/read.cpp
  src/falsify/search.cpp
  src/falsify/run_all.cpp
  src/study/controller_name.cpp
  src/study/survival.cpp
  src/study/executor.cpp
  src/plot/gnuplot.cpp
  src/study/compare.cpp
  src/report/comparison.cpp
  src/study/stats.cpp
  src/study/campaign_run.cpp
  src/study/envelope.cpp
  src/study/tuning.cpp
  src/study/reproduce_paper.cpp
  src/study/reproduce_claim6.cpp
  src/study/reproduce_realistic.cpp
  src/study/reproduce_tuned.cpp
  src/study/reproduce_survival.cpp
  src/study/reproduce_crazyflie.cpp
  src/study/reproduce_worst.cpp
  src/report/number.cpp
  src/report/figures.cpp
  src/report/campaign.cpp
  src/report/campaign_figures.cpp
  src/report/envelope.cpp
  src/report/tuning.cpp
  src/report/falsify.cpp
  src/report/tuned_comparison.cpp
  src/report/reproduce_paper.cpp
  src/report/reproduce_finding.cpp
  src/report/reproduce_claim6.cpp
  src/report/reproduce_realistic.cpp
  src/report/reproduce_tuned.cpp
  src/report/reproduce_survival.cpp
  src/report/reproduce_crazyflie.cpp
  src/report/reproduce_worst.cpp
)
add_library(quadtwist::quadtwist ALIAS quadtwist)
target_include_directories(quadtwist PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:include>)
target_compile_features(quadtwist PUBLIC cxx_std_20)
# Header-only or build-only dependencies stay out of the installed package's interface.
target_link_libraries(quadtwist
  PUBLIC Eigen3::Eigen fmt::fmt quadtwist::sleef
  PRIVATE yaml-cpp NLopt::nlopt TBB::tbb $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
          $<BUILD_INTERFACE:quadtwist_warnings>)
# The headers only (Debian's xsimd target also names xtl, which the lanes do not use).
target_include_directories(quadtwist SYSTEM PRIVATE ${xsimd_INCLUDE_DIRS})
# The lane kernels (src/batch/kernel_impl.hpp): no FMA contraction, so each lane performs the
# scalar law's operations; the AVX2 one is built for AVX2 and called only where the CPU has it.
set(QUADTWIST_LANE_KERNEL_OPTIONS -ffp-contract=off)
set(QUADTWIST_LANE_AVX2_OPTIONS -ffp-contract=off)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  list(APPEND QUADTWIST_LANE_AVX2_OPTIONS -mavx2)
endif()
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  set_source_files_properties(src/math/batched_avx.cpp PROPERTIES COMPILE_OPTIONS "-mavx")
endif()
set_source_files_properties(src/batch/kernel_default.cpp PROPERTIES
  COMPILE_OPTIONS "${QUADTWIST_LANE_KERNEL_OPTIONS}")
set_source_files_properties(src/batch/kernel_avx2.cpp PROPERTIES
  COMPILE_OPTIONS "${QUADTWIST_LANE_AVX2_OPTIONS}")
target_compile_definitions(quadtwist PUBLIC QUADTWIST_VERSION="${PROJECT_VERSION}")
# One build of the library serves the CLI (a position-independent executable, as g++ makes by
# default), the tests and the Python module (a shared object, which needs position-independent
# code); -fno-semantic-interposition keeps the calls inside the library direct and inlinable.
set_target_properties(quadtwist PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(quadtwist PRIVATE -fno-semantic-interposition)
# errno is never read: let sqrt inline (results are unchanged, IEEE sqrt is exact).
target_compile_options(quadtwist PRIVATE -fno-math-errno)
# Every file of the library: no a·b + c contracted into an FMA (a CPU with FMA and one without
# give the same bits), no -ffast-math, the default floating-point environment (docs/determinism.md).
target_compile_options(quadtwist PRIVATE -ffp-contract=off)
# `reproduce` section 9 (src/study/reproduce_survival.cpp) flies campaigns/envelope-laws.yaml and
# tunings/envelope-laws.yaml as written (docs/campaigns.md#which-law-survives): their text is
# compiled into the library.
file(READ ${PROJECT_SOURCE_DIR}/campaigns/envelope-laws.yaml QUADTWIST_ENVELOPE_LAWS_CAMPAIGN)
file(READ ${PROJECT_SOURCE_DIR}/tunings/envelope-laws.yaml QUADTWIST_ENVELOPE_LAWS_TUNING)
# The realistic uncertainty of claim 6 and section 8 is the `vary` block of
# campaigns/realistic.yaml (study/reproduce_claim6.hpp).
file(READ ${PROJECT_SOURCE_DIR}/campaigns/realistic.yaml QUADTWIST_REALISTIC_CAMPAIGN)
# `reproduce` section 9.2 flies campaigns/envelope-crazyflie.yaml (study/reproduce_crazyflie.hpp).
file(READ ${PROJECT_SOURCE_DIR}/campaigns/envelope-crazyflie.yaml
     QUADTWIST_ENVELOPE_CRAZYFLIE_CAMPAIGN)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/campaigns/envelope-laws.yaml ${PROJECT_SOURCE_DIR}/tunings/envelope-laws.yaml
  ${PROJECT_SOURCE_DIR}/campaigns/realistic.yaml ${PROJECT_SOURCE_DIR}/campaigns/envelope-crazyflie.yaml)
configure_file(src/study/study_files.hpp.in ${PROJECT_BINARY_DIR}/generated/study_files.hpp @ONLY)
target_include_directories(quadtwist PRIVATE $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
include(src/html/html.cmake)  # report.html
include(src/export/crazyflie_app.cmake)  # quadtwist export crazyflie (docs/embedded.md#crazyflie)

# The MuJoCo plant (docs/model.md#mujoco): Debian's libmujoco-dev when found; without it the
# project builds, and a scenario with plant.model: mujoco is refused (exit 2) saying so.
option(QUADTWIST_MUJOCO "Build the MuJoCo plant when MuJoCo is found" ON)
# Debian's mujocoConfig.cmake names /usr/include/libqhull_r/ in its include path, a folder only
# libqhull-dev makes (MuJoCo's own headers need none of it): the header and library are found
# directly instead.
if(QUADTWIST_MUJOCO)
  find_path(QUADTWIST_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  find_library(QUADTWIST_MUJOCO_LIBRARY mujoco)
endif()
if(QUADTWIST_MUJOCO AND QUADTWIST_MUJOCO_INCLUDE_DIR AND QUADTWIST_MUJOCO_LIBRARY)
  target_sources(quadtwist PRIVATE src/plant/mujoco.cpp)
  if(NOT QUADTWIST_MUJOCO_INCLUDE_DIR IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
    set_property(SOURCE src/plant/mujoco.cpp APPEND PROPERTY INCLUDE_DIRECTORIES
      ${QUADTWIST_MUJOCO_INCLUDE_DIR})
  endif()
  target_link_libraries(quadtwist PRIVATE $<BUILD_INTERFACE:${QUADTWIST_MUJOCO_LIBRARY}>)
  # The installed static library links MuJoCo's shared one (quadtwistConfig.cmake).
  set(QUADTWIST_MUJOCO_DEPENDENCY
    "set_property(TARGET quadtwist::quadtwist APPEND PROPERTY INTERFACE_LINK_LIBRARIES \"${QUADTWIST_MUJOCO_LIBRARY}\")  # the MuJoCo plant")
  message(STATUS "MuJoCo (${QUADTWIST_MUJOCO_LIBRARY}): plant.model: mujoco is built")
else()
  target_sources(quadtwist PRIVATE src/plant/no_mujoco.cpp)
  set(QUADTWIST_MUJOCO_DEPENDENCY "")
  message(STATUS "MuJoCo not found (Debian libmujoco-dev) or QUADTWIST_MUJOCO=OFF: no MuJoCo plant")
endif()
# The project's own files a built-in preset refers to (vehicles/*.xml of plant.mujoco.file).
set_property(SOURCE src/io/scenario_plant.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  QUADTWIST_DATA_DIR="${PROJECT_SOURCE_DIR}")

include(GNUInstallDirs)
add_executable(quadtwist_cli app/main.cpp app/run.cpp app/check.cpp app/compare.cpp app/reproduce.cpp app/campaign.cpp
  app/mpi_ranks.cpp app/tune.cpp app/export.cpp app/falsify.cpp)
set_target_properties(quadtwist_cli PROPERTIES OUTPUT_NAME quadtwist)
# MPI campaigns (docs/campaigns.md): when OpenMPI is found, `mpirun -np K quadtwist campaign ...`
# shares the flights among K ranks; without a launcher it runs as one process. MPI lives in the
# module quadtwist-mpi.so (app/mpi_plugin.hpp), opened only under a launcher, so no other command
# loads MPI's libraries at start-up (docs/performance.md#start-up).
option(QUADTWIST_MPI "Build campaigns with MPI when found" ON)
if(QUADTWIST_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    add_library(quadtwist_mpi MODULE app/mpi_plugin.cpp)
    set_target_properties(quadtwist_mpi PROPERTIES OUTPUT_NAME quadtwist-mpi PREFIX ""
      CXX_VISIBILITY_PRESET hidden BUILD_WITH_INSTALL_RPATH ON INSTALL_RPATH_USE_LINK_PATH ON)
    # The C API only: no deprecated C++ bindings through <mpi.h>, so the linker (--as-needed)
    # leaves out their library.
    target_compile_definitions(quadtwist_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
    target_link_libraries(quadtwist_mpi PRIVATE MPI::MPI_CXX quadtwist_warnings)
    install(TARGETS quadtwist_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/quadtwist)
    # Installed, the module is found from bin/ through this relative folder.
    file(RELATIVE_PATH quadtwist_plugin_reldir ${CMAKE_INSTALL_FULL_BINDIR}
      ${CMAKE_INSTALL_FULL_LIBDIR}/quadtwist)
    target_compile_definitions(quadtwist_cli PRIVATE QUADTWIST_HAVE_MPI=1
      QUADTWIST_PLUGIN_RELDIR="${quadtwist_plugin_reldir}")
    target_link_libraries(quadtwist_cli PRIVATE ${CMAKE_DL_LIBS})
    add_dependencies(quadtwist_cli quadtwist_mpi)
  endif()
endif()
target_link_libraries(quadtwist_cli PRIVATE quadtwist CLI11::CLI11 TBB::tbb nlohmann_json::nlohmann_json quadtwist_warnings)
# The library only: the loop and everything it calls live there; app/ parses and prints.
quadtwist_pgo(quadtwist)
# `quadtwist --version` names the build (docs/performance.md#pgo).
quadtwist_pgo_kind(quadtwist_build_kind)
target_compile_definitions(quadtwist_cli PRIVATE QUADTWIST_BUILD_KIND="${quadtwist_build_kind}")
# The run path: the folders of the linked libraries outside the system's, the same in the build
# tree as installed (none on Debian). The build tree's default path, padded for its rewrite at
# install, ends in an empty entry, which the loader reads as the current folder.
set_target_properties(quadtwist_cli PROPERTIES BUILD_WITH_INSTALL_RPATH ON
  INSTALL_RPATH_USE_LINK_PATH ON)

if(QUADTWIST_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(QUADTWIST_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(QUADTWIST_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# docs/embedded.md: the float law cross-compiled for a Cortex-M4F and tested under QEMU (firmware/);
# on by default when arm-none-eabi-g++ and qemu-system-arm are installed.
find_program(QUADTWIST_ARM_CXX arm-none-eabi-g++)
find_program(QUADTWIST_QEMU_ARM qemu-system-arm)
if(QUADTWIST_ARM_CXX AND QUADTWIST_QEMU_ARM)
  set(quadtwist_firmware_default ON)
else()
  set(quadtwist_firmware_default OFF)
endif()
option(QUADTWIST_BUILD_FIRMWARE "Cross-compile the float law for a Cortex-M4F, test it under QEMU"
       ${quadtwist_firmware_default})
if(QUADTWIST_BUILD_FIRMWARE AND QUADTWIST_BUILD_TESTS)
  add_subdirectory(firmware)
endif()

# `cmake --install`: the library, its headers, the CLI and the CMake package
# quadtwist::quadtwist (find_package(quadtwist); examples/cmake-consumer uses it).
include(CMakePackageConfigHelpers)
install(TARGETS quadtwist EXPORT quadtwistTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS quadtwist_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/quadtwist DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(quadtwist_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/quadtwist)
install(EXPORT quadtwistTargets NAMESPACE quadtwist:: DESTINATION ${quadtwist_cmake_dir})
# Eigen3 and fmt are PUBLIC; yaml-cpp is the static library's private link dependency.
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/quadtwistConfig.cmake @ONLY CONTENT [=[
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.4 NO_MODULE)
find_dependency(fmt)
find_dependency(yaml-cpp)
find_dependency(NLopt)
find_dependency(TBB)
include("${CMAKE_CURRENT_LIST_DIR}/quadtwistSleef.cmake")  # quadtwist::sleef, the project's math
include("${CMAKE_CURRENT_LIST_DIR}/quadtwistTargets.cmake")
@QUADTWIST_MUJOCO_DEPENDENCY@
]=])
write_basic_package_version_file(${PROJECT_BINARY_DIR}/quadtwistConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/quadtwistConfig.cmake
              ${PROJECT_BINARY_DIR}/quadtwistConfigVersion.cmake
        DESTINATION ${quadtwist_cmake_dir})
install(FILES cmake/sleef.cmake DESTINATION ${quadtwist_cmake_dir} RENAME quadtwistSleef.cmake)
if(QUADTWIST_BUILD_TESTS)
  # Install into a temporary prefix, build and run examples/cmake-consumer against it.
  set(quadtwist_consumer_args -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
  if(QUADTWIST_SANITIZE)
    list(APPEND quadtwist_consumer_args "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
  endif()
  add_test(NAME install.cmake_consumer
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/test-install.sh ${PROJECT_BINARY_DIR}
                   ${quadtwist_consumer_args})
  set_tests_properties(install.cmake_consumer PROPERTIES TIMEOUT 300)
endif()

# docs/python.md: the Python module `quadtwist` (src/bindings/python, docs/python.md); on by
# default when pybind11 and a Python with numpy and its headers are found.
include(src/bindings/python/detect.cmake)
option(QUADTWIST_PYTHON "Build the Python module quadtwist (pybind11)" ${quadtwist_python_default})
if(QUADTWIST_PYTHON)
  add_subdirectory(src/bindings/python)
elseif(quadtwist_python_why)
  message(STATUS "quadtwist: no Python module (${quadtwist_python_why})")
endif()
