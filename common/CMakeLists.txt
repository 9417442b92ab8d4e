# common: what master and worker share, one static library per seam, each linking only what it
# needs (docs/architecture.md "Layers and targets"):
#   base     errors, the config reader, random streams, text files, process use, signals
#   genome   the genome, its XML, its key, its rules, tree evaluation, infix, the stages
#   trial    what a trial is: SimDef, trial specs and results, the evolution's trials, fitness
#            and its aggregate, the batch-evaluator interface
#   run      the files of a run and of an experiment: stats.csv, summary.json, best files,
#            config.toml, the lock, checkpoints, the hall of fame
#   cluster  the wire protocol, the envelope, the dispatcher over an abstract Transport
#   mpi      MPI's lifetime and the Transport over MPI_COMM_WORLD: the only code that links MPI
# snakebot_common gathers all but mpi, for the layers above.
function(snakebot_common_library name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  snakebot_target_options(${name})
endfunction()

snakebot_common_library(snakebot_base base)
target_link_libraries(snakebot_base PUBLIC tomlplusplus::tomlplusplus)

snakebot_common_library(snakebot_genome genome)
target_link_libraries(snakebot_genome PUBLIC snakebot_base Eigen3::Eigen pugixml::pugixml)

snakebot_common_library(snakebot_trial trial)
target_link_libraries(snakebot_trial PUBLIC snakebot_genome)

snakebot_common_library(snakebot_run_files run)
target_link_libraries(snakebot_run_files PUBLIC snakebot_trial)
# JSON only in run/run_summary.cpp: its header does not expose it.
target_link_libraries(snakebot_run_files PRIVATE nlohmann_json::nlohmann_json)

# The MPI files are their own target below: the cluster library works over any Transport.
file(GLOB SNAKEBOT_CLUSTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cluster/*.cpp)
list(FILTER SNAKEBOT_CLUSTER_SOURCES EXCLUDE REGEX "/mpi_[^/]*\\.cpp$")
add_library(snakebot_cluster STATIC ${SNAKEBOT_CLUSTER_SOURCES})
target_include_directories(snakebot_cluster PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snakebot_cluster PUBLIC snakebot_trial)
snakebot_target_options(snakebot_cluster)

add_library(snakebot_mpi STATIC ${CMAKE_CURRENT_SOURCE_DIR}/cluster/mpi_env.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cluster/mpi_transport.cpp)
target_link_libraries(snakebot_mpi PUBLIC snakebot_cluster MPI::MPI_CXX)
snakebot_target_options(snakebot_mpi)

add_library(snakebot_common INTERFACE)
target_link_libraries(snakebot_common INTERFACE snakebot_base snakebot_genome snakebot_trial
  snakebot_run_files snakebot_cluster)
