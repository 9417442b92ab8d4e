# report: reads an experiment folder (run folders of every approach) and writes the paper's Table 2,
# Figure 5 and the robustness table as Markdown, CSV and gnuplot PNGs. Never includes master/.
file(GLOB SNAKEBOT_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(snakebot_report STATIC ${SNAKEBOT_REPORT_SOURCES})
# The simulation (worker) re-runs best genomes for Figure 6 and the robustness table.
target_link_libraries(snakebot_report PUBLIC snakebot_common snakebot_worker)
snakebot_target_options(snakebot_report)
