# Benchmark programs (not tests): each prints its measurements; see docs/results.md "Performance" and docs/architecture.md "Benchmarks".
file(GLOB SNAKEBOT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${SNAKEBOT_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE snakebot_master snakebot_worker snakebot_mpi)
  target_compile_definitions(${name} PRIVATE SNAKEBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  snakebot_target_options(${name})
endforeach()
