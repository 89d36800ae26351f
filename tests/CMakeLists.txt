# Unit tests (GoogleTest, pure physics headers) and integration tests (the built liggghts).
find_package(GTest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# the tests import the project's Python helpers (scripts/mcgtools) and tools (scripts/*.py)
set(MCG_PYTHONPATH ${CMAKE_SOURCE_DIR}/scripts)

file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(mcg_unit_tests ${UNIT_SOURCES})
target_include_directories(mcg_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/src-plugin/physics)
target_compile_options(mcg_unit_tests PRIVATE -Wall -Wextra)
set_target_properties(mcg_unit_tests PROPERTIES CXX_STANDARD 14)
target_link_libraries(mcg_unit_tests PRIVATE GTest::gtest GTest::gtest_main Eigen3::Eigen)
include(GoogleTest)
gtest_discover_tests(mcg_unit_tests PROPERTIES LABELS unit)

# Python tests: one CTest test per unittest class of each <dir>/test_<module>.py, named
# <module>.<class in snake_case> (test_refine.py's RefineDenseBed: refine.refine_dense_bed), run in
# <dir> against the built binaries; a new class or module needs no line here
set(MCG_PY_ENV "PYTHONPATH=${MCG_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1")
function(mcg_python_tests dir env label timeout)
  file(GLOB modules CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/test_*.py)
  foreach(path ${modules})
    get_filename_component(module ${path} NAME_WE)
    string(REGEX REPLACE "^test_" "" short ${module})
    file(STRINGS ${path} lines REGEX "^class [A-Za-z0-9_]+\\(.*unittest\\.TestCase\\)")
    foreach(line ${lines})
      string(REGEX REPLACE "^class ([A-Za-z0-9_]+)\\(.*" "\\1" cls "${line}")
      string(REGEX REPLACE "([a-z0-9])([A-Z])" "\\1_\\2" snake "${cls}")
      string(TOLOWER "${snake}" snake)
      add_test(NAME ${short}.${snake} COMMAND ${Python3_EXECUTABLE} -m unittest -v ${module}.${cls}
               WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
      set_tests_properties(${short}.${snake} PROPERTIES ENVIRONMENT "${env}" LABELS ${label} TIMEOUT ${timeout})
    endforeach()
  endforeach()
endfunction()

# integration tests (tests/integration: contact models, factors, zones and growth, examples,
# transitions, adapt, balance, inheritance, the LIGGGHTS patches, the README's quick start)
mcg_python_tests(integration "LIGGGHTS_BIN=$<TARGET_FILE:liggghts>;${MCG_PY_ENV}" integration 1200)

# the progress report of the ladder drivers (mcgtools/progress.py's self-check) and the
# shared helpers' own checks (mcgtools/selftest.py)
add_test(NAME scripts.progress COMMAND ${Python3_EXECUTABLE} -m mcgtools.progress)
add_test(NAME scripts.mcgtools COMMAND ${Python3_EXECUTABLE} -m unittest -v mcgtools.selftest)
# the README's results table is the committed CSVs' (scripts/results_table.py writes it)
add_test(NAME scripts.results_table COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/results_table.py --check)
set_tests_properties(scripts.results_table PROPERTIES LABELS unit)
set_tests_properties(scripts.progress scripts.mcgtools PROPERTIES LABELS unit
                     ENVIRONMENT "PYTHONPATH=${MCG_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1")
set_tests_properties(scripts.progress PROPERTIES PASS_REGULAR_EXPRESSION "^ok")

# the longest DEM tests first (seconds on one core; see the CFD tests below)
set_tests_properties(refine.refine_dense_bed PROPERTIES COST 400)
set_tests_properties(examples.conical_hopper PROPERTIES COST 300)
set_tests_properties(examples.rectangular_hopper PROPERTIES COST 200)

# tests that start MPI ranks hold that many cores, so that CTest -j N does not stack them on
# the cores of other tests (the harnesses also let Open MPI yield and bind nothing:
# scripts/mcgtools/mpi.py)
set_tests_properties(balance.gas balance.discharge factor.factor liggghts_fixes.neighbor_multi
                     restart.restart_discharge zones.outlet_exits fuzz.fuzz adapt.adapt growth.growth_never_outgrows_its_lists PROPERTIES PROCESSORS 2)
set_tests_properties(coarsen.pairing conservation.conservation PROPERTIES PROCESSORS 3)

# DEM-CFD verification tests: only when the CFD part is built (MCG_CFD)
if(MCG_HAVE_CFD)
  # tests/cfd: the solver's verification cases (cfd.*) and the Wurster example (wurster.*)
  mcg_python_tests(cfd "MCG_DEMFOAM=$<TARGET_FILE:mcgDEMFoam>;WM_PROJECT_DIR=/usr/share/openfoam;${MCG_PY_ENV}" cfd 3600)
  set_tests_properties(cfd.packed_bed PROPERTIES PROCESSORS 2)
  # the longest tests first (seconds on one core of the 2-core machine; CTest starts the
  # highest cost first when it has no timings of its own, as on a fresh clone)
  set_tests_properties(cfd.fluidised_bed PROPERTIES COST 600)
  set_tests_properties(cfd.fluidised_bed_gas PROPERTIES COST 350)
  set_tests_properties(wurster.continue PROPERTIES COST 120)
endif()
