# liggghts-mcg: LIGGGHTS-PUBLIC 3.8.0 with the multi-level coarse-graining plugin compiled in.
#
#   cmake -S . -B build [-DLIGGGHTS_SOURCE_DIR=<LIGGGHTS-PUBLIC 3.x tree>]
#   cmake --build build -j2
#
# Without LIGGGHTS_SOURCE_DIR the build takes Debian's source tarball from the cache that
# scripts/setup (scripts/fetch-liggghts) fills. Either way LIGGGHTS is copied into the build
# directory (the user's tree is never modified), the project's compatibility patches from
# scripts/patches/ are applied to that copy, and the plugin styles from src-plugin/liggghts/ are
# dropped flat into it so that LIGGGHTS' Make.sh registers them.
cmake_minimum_required(VERSION 3.18)
project(liggghts_mcg VERSION 0.1.0 LANGUAGES C CXX)

set(LIGGGHTS_SOURCE_DIR "" CACHE PATH "LIGGGHTS-PUBLIC 3.x tree to build (default: Debian's 3.8.0 source tarball from the cache)")
if(DEFINED ENV{LIGGGHTS_MCG_CACHE})
  set(_cache_default "$ENV{LIGGGHTS_MCG_CACHE}")
elseif(DEFINED ENV{XDG_CACHE_HOME})
  set(_cache_default "$ENV{XDG_CACHE_HOME}/liggghts-mcg")
else()
  set(_cache_default "$ENV{HOME}/.cache/liggghts-mcg")
endif()
set(MCG_CACHE_DIR "${_cache_default}" CACHE PATH "where scripts/fetch-liggghts keeps the LIGGGHTS source tarball")
option(MCG_BUILD_TESTS "build the unit tests and register the CTest suite" ON)
set(MCG_CFD "AUTO" CACHE STRING "build the DEM-CFD solver mcgDEMFoam (OpenFOAM v1912): AUTO (when OpenFOAM is found), ON, OFF")
set_property(CACHE MCG_CFD PROPERTY STRINGS AUTO ON OFF)
set(OPENFOAM_SOURCE_DIR "${_cache_default}/openfoam-src/openfoam-OpenFOAM-v1912.200626" CACHE PATH
    "OpenFOAM v1912 source tree with lnInclude directories (scripts/setup-openfoam prepares it)")
set(OPENFOAM_LIB_DIR "/usr/lib" CACHE PATH "where OpenFOAM's libraries are installed (Debian: /usr/lib)")

set(MCG_LIGGGHTS_TARBALL "liggghts_3.8.0+repack1.orig.tar.xz")
set(MCG_LIGGGHTS_SHA256 "c18721d9a870c5170f03b91e4f1ffe13335c66ed1f0ff2c64ebd3be91c37867a")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "build type" FORCE)
endif()
# Upstream LIGGGHTS' own flags (-O2 -funroll-loops -fstrict-aliasing), measured faster than
# Debian's binary; warnings of the LIGGGHTS core are not ours to fix.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -funroll-loops -fstrict-aliasing -DNDEBUG")
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # base_dir makes cache hits independent of where the checkout lies.
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_BINARY_DIR} CCACHE_NOHASHDIR=1 ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CMAKE_CXX_COMPILER_LAUNCHER})
  message(STATUS "liggghts-mcg: using ccache ${CCACHE_PROGRAM}")
endif()

find_package(MPI REQUIRED COMPONENTS C)

include(scripts/cmake/LiggghtsTree.cmake)
mcg_prepare_liggghts_tree(LIGGGHTS_SRC)   # sets LIGGGHTS_SRC to the private, patched src/

# ---------------------------------------------------------------- LIGGGHTS + plugin
file(GLOB LIGGGHTS_SOURCES CONFIGURE_DEPENDS "${LIGGGHTS_SRC}/*.cpp")
list(REMOVE_ITEM LIGGGHTS_SOURCES "${LIGGGHTS_SRC}/main.cpp")
# the plugin's own sources are compiled from src-plugin/liggghts/ (their copies in the tree
# only feed LIGGGHTS' style registries), with warnings on; LIGGGHTS' core keeps its -w
file(GLOB MCG_PLUGIN_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/src-plugin/liggghts/*.cpp")
foreach(f ${MCG_PLUGIN_SOURCES})
  get_filename_component(n "${f}" NAME)
  list(REMOVE_ITEM LIGGGHTS_SOURCES "${LIGGGHTS_SRC}/${n}")
endforeach()

add_library(liggghts_obj OBJECT ${LIGGGHTS_SOURCES})
target_include_directories(liggghts_obj PUBLIC "${LIGGGHTS_SRC}" "${CMAKE_SOURCE_DIR}/src-plugin/physics")
target_compile_definitions(liggghts_obj PUBLIC OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX LAMMPS_GZIP)
target_compile_options(liggghts_obj PRIVATE -w)
target_link_libraries(liggghts_obj PUBLIC MPI::MPI_C)
set_target_properties(liggghts_obj PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS ON)

# LIGGGHTS' headers as system headers: their warnings are not the plugin's. MCG_WERROR=ON
# (CI) turns a warning in plugin code into an error.
option(MCG_WERROR "treat warnings in the plugin's sources as errors" OFF)
add_library(mcg_plugin_obj OBJECT ${MCG_PLUGIN_SOURCES})
target_include_directories(mcg_plugin_obj PRIVATE "${CMAKE_SOURCE_DIR}/src-plugin/liggghts"
                           "${CMAKE_SOURCE_DIR}/src-plugin/physics")
target_include_directories(mcg_plugin_obj SYSTEM PRIVATE "${LIGGGHTS_SRC}")
# Eigen (header-only, libeigen3-dev) for the physics headers' vector algebra
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(mcg_plugin_obj PRIVATE Eigen3::Eigen)
target_compile_definitions(mcg_plugin_obj PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX LAMMPS_GZIP)
target_compile_options(mcg_plugin_obj PRIVATE -Wall -Wextra $<$<BOOL:${MCG_WERROR}>:-Werror>)
# error messages name the plugin's files relative to the checkout (src-plugin/liggghts/...), as
# LIGGGHTS' own name theirs, not by the build machine's absolute path
target_compile_options(mcg_plugin_obj PRIVATE "-fmacro-prefix-map=${CMAKE_SOURCE_DIR}/="
                       "-fmacro-prefix-map=${CMAKE_BINARY_DIR}/=")
target_link_libraries(mcg_plugin_obj PUBLIC MPI::MPI_C)
set_target_properties(mcg_plugin_obj PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS ON)

add_library(liggghts_shared SHARED $<TARGET_OBJECTS:liggghts_obj> $<TARGET_OBJECTS:mcg_plugin_obj>)
target_link_libraries(liggghts_shared PUBLIC MPI::MPI_C)
target_include_directories(liggghts_shared PUBLIC "${LIGGGHTS_SRC}" "${CMAKE_SOURCE_DIR}/src-plugin/physics")
target_compile_definitions(liggghts_shared PUBLIC OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
set_target_properties(liggghts_shared PROPERTIES OUTPUT_NAME liggghts_mcg)

add_executable(liggghts "${LIGGGHTS_SRC}/main.cpp" $<TARGET_OBJECTS:liggghts_obj> $<TARGET_OBJECTS:mcg_plugin_obj>)
target_include_directories(liggghts PRIVATE "${LIGGGHTS_SRC}")
target_compile_definitions(liggghts PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
target_compile_options(liggghts PRIVATE -w)
target_link_libraries(liggghts PRIVATE MPI::MPI_C)
set_target_properties(liggghts PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")

# ---------------------------------------------------------------- DEM-CFD (optional)
set(_cfd_found OFF)
if(EXISTS "${OPENFOAM_SOURCE_DIR}/.mcg-ready" AND EXISTS "${OPENFOAM_LIB_DIR}/libOpenFOAM.so")
  set(_cfd_found ON)
endif()
if(MCG_CFD STREQUAL "ON" AND NOT _cfd_found)
  message(FATAL_ERROR "MCG_CFD=ON but OpenFOAM v1912 was not found (source tree ${OPENFOAM_SOURCE_DIR}, "
                      "libraries ${OPENFOAM_LIB_DIR}): run scripts/setup --cfd")
endif()
if(MCG_CFD STREQUAL "ON" OR (MCG_CFD STREQUAL "AUTO" AND _cfd_found))
  message(STATUS "liggghts-mcg: building the DEM-CFD solver mcgDEMFoam (OpenFOAM ${OPENFOAM_SOURCE_DIR})")
  add_subdirectory(src-plugin/cfd)
  set(MCG_HAVE_CFD ON)
else()
  message(STATUS "liggghts-mcg: DEM-CFD part off (no OpenFOAM v1912 found, or MCG_CFD=OFF)")
  set(MCG_HAVE_CFD OFF)
endif()

# ---------------------------------------------------------------- tests
if(MCG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
