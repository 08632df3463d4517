cmake_minimum_required(VERSION 3.18)
project(bplbm VERSION 0.1.0 LANGUAGES CXX)

# --- build type and flags ----------------------------------------------------
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BPLBM_NATIVE "Tune for the build machine (-march=native)" ON)
option(BPLBM_WITH_LIGGGHTS "Build the LIGGGHTS styles and the bplbm executable" ON)
option(BPLBM_WITH_MPI "Build lbm_lib's MPI block decomposition" ON)
option(BPLBM_WITH_VTK "Build lbm_lib's VTK output" ON)
option(BPLBM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BPLBM_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(BPLBM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer (scripts/sanitize.sh)"
       OFF)

# Flags for the project's own targets only (not for third-party headers).
set(BPLBM_WARNINGS -Wall -Wextra)
set(BPLBM_ARCH_FLAGS "")
if(BPLBM_NATIVE)
  set(BPLBM_ARCH_FLAGS -march=native)
endif()
add_library(bplbm_flags INTERFACE)
target_compile_options(bplbm_flags INTERFACE ${BPLBM_WARNINGS} ${BPLBM_ARCH_FLAGS})
if(BPLBM_SANITIZE)
  set(BPLBM_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                            -fno-omit-frame-pointer)
  target_compile_options(bplbm_flags INTERFACE ${BPLBM_SANITIZER_FLAGS})
  target_link_options(bplbm_flags INTERFACE ${BPLBM_SANITIZER_FLAGS})
endif()

# --- dependencies (Debian packages: scripts/install_deps.sh) -----------------
find_package(OpenMP COMPONENTS CXX)
find_package(Eigen3 3.3 NO_MODULE)
if(BPLBM_WITH_MPI OR BPLBM_WITH_LIGGGHTS)
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX)
  if(NOT MPI_FOUND)
    message(FATAL_ERROR "MPI not found: install Debian packages openmpi-bin libopenmpi-dev "
                        "(scripts/install_deps.sh), or configure with -DBPLBM_WITH_MPI=OFF "
                        "-DBPLBM_WITH_LIGGGHTS=OFF")
  endif()
endif()
if(BPLBM_WITH_VTK)
  find_package(VTK COMPONENTS CommonCore CommonDataModel IOXML IOParallelXML)
  if(NOT VTK_FOUND)
    message(FATAL_ERROR "VTK not found: install Debian package libvtk9-dev "
                        "(scripts/install_deps.sh), or configure with -DBPLBM_WITH_VTK=OFF")
  endif()
endif()

if(BPLBM_WITH_LIGGGHTS)
  find_path(LIGGGHTS_INCLUDE_DIR lammps.h PATHS /usr/include/liggghts NO_DEFAULT_PATH)
  find_library(LIGGGHTS_LIBRARY liggghts)
  if(NOT LIGGGHTS_INCLUDE_DIR OR NOT LIGGGHTS_LIBRARY)
    message(FATAL_ERROR "LIGGGHTS 3.8 not found (need /usr/include/liggghts/lammps.h and "
                        "libliggghts.so): install Debian packages liggghts libliggghts-dev "
                        "(scripts/install_deps.sh), or configure with -DBPLBM_WITH_LIGGGHTS=OFF")
  endif()
  add_library(LIGGGHTS::liggghts UNKNOWN IMPORTED)
  set_target_properties(LIGGGHTS::liggghts PROPERTIES
    IMPORTED_LOCATION "${LIGGGHTS_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LIGGGHTS_INCLUDE_DIR}")
  find_program(LIGGGHTS_EXECUTABLE liggghts)
endif()

# --- components --------------------------------------------------------------
add_subdirectory(lbm_lib)
if(BPLBM_WITH_LIGGGHTS)
  add_subdirectory(liggghts_fix)
endif()

if(BPLBM_BUILD_TESTS)
  find_package(GTest)
  if(NOT GTest_FOUND)
    message(FATAL_ERROR "GoogleTest not found: install Debian package libgtest-dev "
                        "(scripts/install_deps.sh), or configure with -DBPLBM_BUILD_TESTS=OFF")
  endif()
  enable_testing()
  add_subdirectory(tests)
endif()

if(BPLBM_BUILD_BENCHMARKS AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark)
  if(NOT benchmark_FOUND)
    message(FATAL_ERROR "Google Benchmark not found: install Debian package libbenchmark-dev "
                        "(scripts/install_deps.sh), or configure with -DBPLBM_BUILD_BENCHMARKS=OFF")
  endif()
  add_subdirectory(bench)
endif()
