# master: the evolution — initialisation, selection, operators, seeding, generation loop, dispatch.
file(GLOB SNAKEBOT_MASTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(snakebot_master STATIC ${SNAKEBOT_MASTER_SOURCES})
target_link_libraries(snakebot_master PUBLIC snakebot_run_files snakebot_cluster spdlog::spdlog)
snakebot_target_options(snakebot_master)
