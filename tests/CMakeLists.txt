# Tests mirror the sources: tests/common/genome/genome_test.cpp <-> common/genome/genome.cpp. One GoogleTest
# executable per library, discovered through CTest; tests needing several ranks run through
# ${MPIEXEC_EXECUTABLE} with a fixed rank count.
find_package(GTest REQUIRED)
include(GoogleTest)

# The MPI launcher's flavour: Open MPI's mpirun needs --oversubscribe for more ranks than cores and
# two variables to run as root; MPICH's (Hydra) needs neither and knows neither.
execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE snakebot_mpiexec_version
  ERROR_VARIABLE snakebot_mpiexec_version TIMEOUT 30)
if(snakebot_mpiexec_version MATCHES "Open MPI|OpenRTE")
  set(SNAKEBOT_MPIEXEC_OVERSUBSCRIBE "--oversubscribe")
  set(SNAKEBOT_MPIEXEC_OPENMPI 1)
  set(SNAKEBOT_MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
else()
  set(SNAKEBOT_MPIEXEC_OVERSUBSCRIBE "")
  set(SNAKEBOT_MPIEXEC_OPENMPI 0)
  set(SNAKEBOT_MPI_ENV "")
endif()

function(snakebot_add_unit_tests name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    SNAKEBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SNAKEBOT_BINARY="$<TARGET_FILE:snakebot>"
    SNAKEBOT_MPIEXEC="${MPIEXEC_EXECUTABLE}" SNAKEBOT_MPIEXEC_OVERSUBSCRIBE="${SNAKEBOT_MPIEXEC_OVERSUBSCRIBE}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(${name} snakebot)
  snakebot_target_options(${name})
  # SNAKEBOT_TEST_LABELS, if set, labels every test of the executable (e.g. "app": tests that
  # start snakebot under mpirun, which CI's sanitizer pass runs without leak checks).
  set(props TIMEOUT 300)
  if(SNAKEBOT_TEST_LABELS)
    list(APPEND props LABELS ${SNAKEBOT_TEST_LABELS})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
endfunction()

snakebot_add_unit_tests(common_tests common snakebot_common)
snakebot_add_unit_tests(worker_tests worker snakebot_worker)
snakebot_add_unit_tests(master_tests master snakebot_master)
# The run-folder fixtures (tests/support/run_folder_fixture.hpp) write the real run config.
snakebot_add_unit_tests(report_tests report snakebot_report snakebot_master nlohmann_json::nlohmann_json)
# Properties of the paper's mechanisms measured on whole trials: they cross master and worker.
snakebot_add_unit_tests(science_tests science snakebot_master snakebot_worker)

# Multi-rank tests: each file in tests/mpi is one program, run under mpiexec once per rank count.
function(snakebot_add_mpi_test name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE snakebot_master snakebot_worker snakebot_mpi GTest::gtest)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  snakebot_target_options(${name})
  foreach(ranks ${ARGN})
    add_test(NAME ${name}_np${ranks}
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${SNAKEBOT_MPIEXEC_OVERSUBSCRIBE}
              ${MPIEXEC_PREFLAGS} $<TARGET_FILE:${name}> ${MPIEXEC_POSTFLAGS})
    set_tests_properties(${name}_np${ranks} PROPERTIES ENVIRONMENT "${SNAKEBOT_MPI_ENV}"
      TIMEOUT 120 LABELS mpi)
  endforeach()
endfunction()

snakebot_add_mpi_test(mpi_roundtrip_test mpi/roundtrip_test.cpp 2)
snakebot_add_mpi_test(mpi_dispatch_test mpi/dispatch_test.cpp 2 4)

# End-to-end tests of the snakebot executable (evolve, resume, signals, ranks).
set(SNAKEBOT_TEST_LABELS app)
# snakebot_worker: tests/app/eval_test.cpp runs in this process the trials it asks `snakebot eval` for.
snakebot_add_unit_tests(app_tests app snakebot_master snakebot_worker nlohmann_json::nlohmann_json)
# What the launcher does when a rank dies or mpirun itself gets a signal differs (tests/app/evolve_signals_test.cpp).
target_compile_definitions(app_tests PRIVATE SNAKEBOT_MPIEXEC_OPENMPI=${SNAKEBOT_MPIEXEC_OPENMPI})
unset(SNAKEBOT_TEST_LABELS)

# The install (tests/install/install_test.sh): `cmake --install` into a temporary prefix, then the
# installed snakebot, run by a user who is not root from a folder outside the repository, evolves
# on one rank and under mpirun with the shipped configs found by name.
add_test(NAME install_prefix
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${MPIEXEC_EXECUTABLE})
set_tests_properties(install_prefix PROPERTIES LABELS "app;install" TIMEOUT 300)

# Scripts (tests/scripts/): scripts/power.py, the power analysis of the runs per arm (Python 3,
# standard library only), checked on the committed laptop pilot in results/laptop/.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME scripts_power
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scripts/power_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts_power PROPERTIES LABELS scripts TIMEOUT 120)
# scripts/calibration_gate.py, issue 21's gate on canonical run folders, on synthetic folders.
add_test(NAME scripts_calibration_gate
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scripts/calibration_gate_test.py
          ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts_calibration_gate PROPERTIES LABELS scripts TIMEOUT 60)
# scripts/seed_gain.py, what the corridor stage added to the shared stage 1's seeds, on synthetic
# report folders.
add_test(NAME scripts_seed_gain
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scripts/seed_gain_test.py
          ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts_seed_gain PROPERTIES LABELS scripts TIMEOUT 60)
# The documentation (README.md, docs/*.md): relative links and their #anchors resolve, no link leaves
# the repository, README stays short (scripts/check_docs.py; the test also checks the checker).
add_test(NAME docs_links
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scripts/docs_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_links PROPERTIES LABELS docs TIMEOUT 60)

# The replay page in a real browser (tests/scripts/replay_browser_test.py): Debian's headless
# Chromium with WebGL on SwiftShader loads pages `snakebot replay` writes, with no console message,
# a drawn canvas, and screenshots at two moments that differ where the snake moved.
add_test(NAME replay_browser
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scripts/replay_browser_test.py
          $<TARGET_FILE:snakebot> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(replay_browser PROPERTIES LABELS browser TIMEOUT 600)
# Videos and filmstrips (tests/scripts/replay_video_test.py): `snakebot replay --video` and
# `--filmstrip` with Chromium and ffmpeg, a GIF and an MP4 of the right format, size and frame
# count whose frames differ, a filmstrip, and no temporary frames left, also when ffmpeg fails.
add_test(NAME replay_video
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scripts/replay_video_test.py
          $<TARGET_FILE:snakebot> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(replay_video PROPERTIES LABELS browser TIMEOUT 300)

# libFuzzer targets (tests/fuzz/), run for a bounded time by scripts/fuzz.sh.
if(SNAKEBOT_FUZZ)
  add_subdirectory(fuzz)
endif()

# slurm/lib.sh's signal passing under the mpirun launcher, without a cluster (a few seconds): TERM
# and INT to the batch shell reach mpirun as USR1, and the run stops for a requeue.
add_test(NAME slurm_lib_signals
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/lib_signals_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(slurm_lib_signals PROPERTIES LABELS slurm TIMEOUT 120
  ENVIRONMENT "${SNAKEBOT_MPI_ENV}")

# Real Slurm tests (tests/slurm/): each starts a cluster (munged, slurmctld, slurmd; two_nodes: two
# slurmd, node1 and node2) in a scratch folder and stops it by PID. They skip (exit 77) only where Slurm cannot be installed.
# One at a time: they share the cluster's ports.
foreach(slurm_test run_mpi_job sbatch_scripts two_nodes)
  add_test(NAME slurm_${slurm_test}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/${slurm_test}_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(slurm_${slurm_test} PROPERTIES LABELS slurm TIMEOUT 300 SKIP_RETURN_CODE 77
    RESOURCE_LOCK slurm_cluster ENVIRONMENT "${SNAKEBOT_MPI_ENV}")
endforeach()
