# common: what master and worker share — genome and its XML, tree evaluation, configuration,
# random streams, the wire protocol, the batch evaluator and dispatcher (over an abstract
# Transport) and checkpoints. It does not link MPI.
file(GLOB SNAKEBOT_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SNAKEBOT_COMMON_SOURCES EXCLUDE REGEX "/mpi_[^/]*\\.cpp$")
add_library(snakebot_common STATIC ${SNAKEBOT_COMMON_SOURCES})
target_include_directories(snakebot_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snakebot_common PUBLIC Eigen3::Eigen pugixml::pugixml spdlog::spdlog
  tomlplusplus::tomlplusplus)
# JSON only in common/run_summary.cpp: its header does not expose it.
target_link_libraries(snakebot_common PRIVATE nlohmann_json::nlohmann_json)
snakebot_target_options(snakebot_common)

# snakebot_mpi: MPI's lifetime (mpi_env) and the Transport over MPI_COMM_WORLD (mpi_transport),
# the only code that links MPI: the executable, the multi-rank tests and the benchmarks use it.
add_library(snakebot_mpi STATIC ${CMAKE_CURRENT_SOURCE_DIR}/mpi_env.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mpi_transport.cpp)
target_link_libraries(snakebot_mpi PUBLIC snakebot_common MPI::MPI_CXX)
snakebot_target_options(snakebot_mpi)
