# liggghts-mcg: the DEM-CFD part (OpenFOAM v1912): the solver mcgDEMFoam, linked with the
# project's LIGGGHTS library (libliggghts_mcg.so) in the same process.
#
# It compiles against the headers of the matching OpenFOAM source tree (prepared by
# scripts/setup-openfoam: lnInclude directories) and links Debian's installed OpenFOAM
# libraries (/usr/lib). Included from the top-level CMakeLists.txt when MCG_CFD is on.

set(OF_SRC "${OPENFOAM_SOURCE_DIR}/src")
set(OF_INCLUDES
  "${OF_SRC}/OpenFOAM/lnInclude"
  "${OF_SRC}/OSspecific/POSIX/lnInclude"
  "${OF_SRC}/finiteVolume/lnInclude"
  "${OF_SRC}/meshTools/lnInclude"
  "${OF_SRC}/TurbulenceModels/turbulenceModels/lnInclude"
  "${OF_SRC}/TurbulenceModels/incompressible/lnInclude"
  "${OF_SRC}/TurbulenceModels/phaseIncompressible/lnInclude"
  "${OF_SRC}/transportModels"
  "${OF_SRC}/transportModels/incompressible/lnInclude"
  "${OF_SRC}/transportModels/incompressible/singlePhaseTransportModel")
foreach(d ${OF_INCLUDES})
  if(NOT IS_DIRECTORY "${d}")
    message(FATAL_ERROR "liggghts-mcg CFD: ${d} is missing: run scripts/setup-openfoam (or scripts/setup --cfd)")
  endif()
endforeach()

set(OF_LIBDIR "${OPENFOAM_LIB_DIR}")
set(OF_LIBS OpenFOAM finiteVolume meshTools turbulenceModels incompressibleTurbulenceModels
            incompressibleTransportModels DPMTurbulenceModels Pstream)
set(OF_LIB_PATHS "")
foreach(l ${OF_LIBS})
  find_library(OF_LIB_${l} NAMES ${l} PATHS "${OF_LIBDIR}" NO_DEFAULT_PATH)
  if(NOT OF_LIB_${l})
    message(FATAL_ERROR "liggghts-mcg CFD: lib${l}.so not found in ${OF_LIBDIR} (apt-get install libopenfoam)")
  endif()
  list(APPEND OF_LIB_PATHS "${OF_LIB_${l}}")
endforeach()

# OpenFOAM's own compile flags (wmake rules linux64Gcc, double precision, 32-bit labels)
set(OF_DEFS WM_DP WM_LABEL_SIZE=32 NoRepository OPENFOAM=1912 OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
set(OF_OPTS -m64 -ftemplate-depth-100 -Wno-old-style-cast -Wno-unused-parameter -Wno-attributes
            -Wno-unknown-pragmas -Wno-deprecated-copy -Wno-class-memaccess)

# the bridge: the only file that sees LIGGGHTS' headers
add_library(mcg_cfd_bridge OBJECT coupling/liggghts_bridge.cpp)
target_include_directories(mcg_cfd_bridge PRIVATE "${CMAKE_SOURCE_DIR}/src-plugin/liggghts" "${CMAKE_SOURCE_DIR}/src-plugin/physics")
target_include_directories(mcg_cfd_bridge SYSTEM PRIVATE "${LIGGGHTS_SRC}")
target_compile_options(mcg_cfd_bridge PRIVATE -Wall -Wextra $<$<BOOL:${MCG_WERROR}>:-Werror>)
target_compile_definitions(mcg_cfd_bridge PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
target_link_libraries(mcg_cfd_bridge PRIVATE MPI::MPI_C)
set_target_properties(mcg_cfd_bridge PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS ON)

# every coupling/*.C: a model is one file pair that registers itself (e.g. coupling/<law>Drag.C)
file(GLOB MCG_COUPLING_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/coupling/*.C")
add_executable(mcgDEMFoam
  solver/mcgDEMFoam.C
  ${MCG_COUPLING_SOURCES}
  $<TARGET_OBJECTS:mcg_cfd_bridge>)
set_source_files_properties(solver/mcgDEMFoam.C ${MCG_COUPLING_SOURCES} PROPERTIES LANGUAGE CXX)
target_include_directories(mcgDEMFoam PRIVATE solver coupling "${CMAKE_SOURCE_DIR}/src-plugin/physics")
target_include_directories(mcgDEMFoam SYSTEM PRIVATE ${OF_INCLUDES})  # OpenFOAM's warnings are not ours
target_compile_definitions(mcgDEMFoam PRIVATE ${OF_DEFS})
target_compile_options(mcgDEMFoam PRIVATE ${OF_OPTS} -Wall -Wextra $<$<BOOL:${MCG_WERROR}>:-Werror>)
set_target_properties(mcgDEMFoam PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF
                      RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}"
                      BUILD_RPATH "${CMAKE_BINARY_DIR};${OF_LIBDIR};${OF_LIBDIR}/openmpi-system")
# --no-as-needed: the turbulence-model libraries register their models at load time
target_link_options(mcgDEMFoam PRIVATE -Wl,--no-as-needed)
target_link_libraries(mcgDEMFoam PRIVATE liggghts_shared ${OF_LIB_PATHS} MPI::MPI_C dl m)
