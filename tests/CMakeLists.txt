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
target_link_libraries(mcg_unit_tests PRIVATE GTest::gtest GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(mcg_unit_tests PROPERTIES LABELS unit)

# integration tests: one CTest test per unittest class, run against the built binary
function(mcg_integration_test name module cls)
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} -m unittest -v ${module}.${cls}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/integration)
  set_tests_properties(${name} PROPERTIES
                       ENVIRONMENT "LIGGGHTS_BIN=$<TARGET_FILE:liggghts>;PYTHONPATH=${MCG_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1"
                       LABELS integration TIMEOUT 1200)
endfunction()

mcg_integration_test(contact.head_on test_contact HeadOn)
mcg_integration_test(contact.wall test_contact Wall)
mcg_integration_test(contact.rolling test_contact Rolling)
mcg_integration_test(factor.insertion test_factor Factor)
mcg_integration_test(factor.bad_input test_factor BadInput)
mcg_integration_test(contact.pile_at_rest test_factor Pile)

# the README's mixed-bed example at a short settling time: counts and an energy bound
mcg_integration_test(example.mixed_bed test_examples MixedBed)

# multi-level coarse graining: zones, growth, conservation, hard cases
mcg_integration_test(mcg.refine_dense_bed test_mcg RefineDenseBed)
mcg_integration_test(mcg.conservation test_mcg Conservation)
mcg_integration_test(mcg.pairing test_mcg Pairing)
mcg_integration_test(mcg.walls test_mcg Walls)
mcg_integration_test(mcg.fast_and_timestep test_mcg FastAndTimestep)
mcg_integration_test(mcg.restart test_mcg Restart)
mcg_integration_test(mcg.restart_discharge test_mcg RestartDischarge)
# seeded random scenes (boundaries, beds, factor ladders, zones, growth rules, laws, 1-2 ranks)
# against the invariants: MCG_FUZZ_SEED, MCG_FUZZ_SCENES, MCG_FUZZ_ONLY select (test_fuzz.py)
mcg_integration_test(mcg.fuzz test_fuzz Fuzz)
mcg_integration_test(mcg.bad_input test_mcg BadInput)

# the rectangular hopper example (the README's main example), as a smoke test
mcg_integration_test(example.rectangular_hopper test_examples RectangularHopper)
mcg_integration_test(example.conical_hopper test_examples ConicalHopper)
mcg_integration_test(example.checkpoints test_examples Checkpoints)
mcg_integration_test(mcg.inheritance test_mcg Inheritance)
mcg_integration_test(mcg.residence test_mcg Residence)
mcg_integration_test(mcg.outlet test_mcg Outlet)
mcg_integration_test(mcg.tags test_mcg Tags)
mcg_integration_test(mcg.fix_order test_mcg FixOrder)
# how new entities inherit per-atom properties: intensive, extensive, LIGGGHTS' bookkeeping
mcg_integration_test(mcg.inherit_extensive test_inherit Extensive)
mcg_integration_test(mcg.inherit_bookkeeping test_inherit Bookkeeping)
mcg_integration_test(mcg.inherit_bad_input test_inherit BadInput)
mcg_integration_test(factor.lost test_factor Lost)
# the project's patches of LIGGGHTS bugs (scripts/patches/), on what a user met
mcg_integration_test(liggghts.error_messages test_liggghts_fixes ErrorMessages)
mcg_integration_test(liggghts.screen_none test_liggghts_fixes ScreenNone)
mcg_integration_test(liggghts.neighbor_multi test_liggghts_fixes NeighborMulti)
# level transitions: refinement and bundling in empty space keep the bed at rest, spin rules,
# growth never outruns the neighbour lists
mcg_integration_test(transitions.isolated test_transitions IsolatedRefinement)
mcg_integration_test(transitions.spin test_transitions SpinThroughGrowth)
mcg_integration_test(transitions.growth_rate test_transitions GrowthRate)
mcg_integration_test(transitions.past_skin test_transitions GrowthPastSkin)
# geometry-adaptive MCG: levels from the resolution number, hysteresis, zones keep priority
mcg_integration_test(adapt.levels test_adapt Adapt)
mcg_integration_test(adapt.bad_input test_adapt AdaptBadInput)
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
# the README's quick-start input, run as written
mcg_integration_test(example.readme_quickstart test_readme QuickStart)
# load balance: cut planes that follow the entities (fix mcg/balance)
mcg_integration_test(balance.gas test_balance Gas)
mcg_integration_test(balance.discharge test_balance Discharge)
mcg_integration_test(balance.bad_input test_balance BadInput)

# the longest DEM tests first (seconds on one core; see the CFD tests below)
set_tests_properties(mcg.refine_dense_bed PROPERTIES COST 400)
set_tests_properties(example.conical_hopper PROPERTIES COST 300)
set_tests_properties(example.rectangular_hopper PROPERTIES COST 200)

# tests that start MPI ranks hold that many cores, so that CTest -j N does not stack them on
# the cores of other tests (the harnesses also let Open MPI yield and bind nothing:
# scripts/mcgtools/mpi.py)
set_tests_properties(balance.gas balance.discharge factor.insertion
                     mcg.restart_discharge mcg.fuzz adapt.levels transitions.past_skin PROPERTIES PROCESSORS 2)
set_tests_properties(mcg.pairing mcg.conservation PROPERTIES PROCESSORS 3)

# DEM-CFD verification tests: only when the CFD part is built (MCG_CFD)
if(MCG_HAVE_CFD)
  function(mcg_cfd_test name cls)
    set(module test_cfd)
    if(ARGC GREATER 2)
      set(module ${ARGV2})
    endif()
    add_test(NAME ${name}
             COMMAND ${Python3_EXECUTABLE} -m unittest -v ${module}.${cls}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/cfd)
    set_tests_properties(${name} PROPERTIES
                         ENVIRONMENT "MCG_DEMFOAM=$<TARGET_FILE:mcgDEMFoam>;WM_PROJECT_DIR=/usr/share/openfoam;PYTHONPATH=${MCG_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1"
                         LABELS cfd TIMEOUT 3600)
  endfunction()
  mcg_cfd_test(cfd.packed_bed PackedBed)
  mcg_cfd_test(cfd.settling SettlingSphere)
  mcg_cfd_test(cfd.settling_difelice SettlingSphereDiFelice)
  mcg_cfd_test(cfd.settling_buoyancy SettlingSphereBuoyancy)
  mcg_cfd_test(cfd.fluidised_bed FluidisedBed)
  mcg_cfd_test(cfd.fluidised_bed_gas FluidisedBedGas)
  mcg_cfd_test(cfd.leaving_the_mesh LeavingTheMesh)
  mcg_cfd_test(cfd.walk_stops_short WalkStopsShort)
  mcg_cfd_test(cfd.bad_input BadInput)
  mcg_cfd_test(example.wurster_generator Generator test_wurster)
  mcg_cfd_test(example.wurster_short_run ShortRun test_wurster)
  mcg_cfd_test(example.wurster_continue Continue test_wurster)
  set_tests_properties(cfd.packed_bed PROPERTIES PROCESSORS 2)
  # the longest tests first (seconds on one core of the 2-core machine; CTest starts the
  # highest cost first when it has no timings of its own, as on a fresh clone)
  set_tests_properties(cfd.fluidised_bed PROPERTIES COST 600)
  set_tests_properties(cfd.fluidised_bed_gas PROPERTIES COST 350)
  set_tests_properties(example.wurster_continue PROPERTIES COST 120)
endif()
