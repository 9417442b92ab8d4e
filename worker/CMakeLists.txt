# worker: the simulation — ODE world, Snakebot body, sensors, scenes, the 16-second trial.
file(GLOB SNAKEBOT_WORKER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(snakebot_worker STATIC ${SNAKEBOT_WORKER_SOURCES})
target_link_libraries(snakebot_worker PUBLIC snakebot_cluster PkgConfig::ODE)
snakebot_target_options(snakebot_worker)
