# report: reads an experiment folder (run folders of every approach) and writes the paper's Table 2,
# Figures 5 and 6 and the robustness table as Markdown, CSV and gnuplot figures (PNG and PDF), the
# replay page of one trial (replay_page.cpp), and the picture of one run (run_report.cpp). Never
# includes master/.
file(GLOB SNAKEBOT_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The replay page inlines three.js and its OrbitControls from Debian's libjs-three (r111), and
# our viewer (report/replay/), all embedded into the binary at build time: neither the page nor
# an installed snakebot reads any of these files at run time. Found at configure time; without
# them the configuration stops here.
find_file(SNAKEBOT_THREE_JS three.min.js PATHS /usr/share/javascript/three/build NO_DEFAULT_PATH
  DOC "three.min.js of Debian's libjs-three, inlined into replay pages")
find_file(SNAKEBOT_THREE_ORBIT_JS OrbitControls.js
  PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH
  DOC "OrbitControls.js of Debian's libjs-three, inlined into replay pages")
if(NOT SNAKEBOT_THREE_JS OR NOT SNAKEBOT_THREE_ORBIT_JS)
  message(FATAL_ERROR "three.js not found: `snakebot replay` inlines three.min.js and "
    "examples/js/controls/OrbitControls.js of Debian's libjs-three (/usr/share/javascript/three/). "
    "Install it (apt-get install libjs-three, or ./scripts/install-deps.sh), or give their paths: "
    "-DSNAKEBOT_THREE_JS=.../three.min.js -DSNAKEBOT_THREE_ORBIT_JS=.../OrbitControls.js")
endif()
set(replay_files
  three_js=${SNAKEBOT_THREE_JS}
  orbit_controls_js=${SNAKEBOT_THREE_ORBIT_JS}
  viewer_html=${CMAKE_CURRENT_SOURCE_DIR}/replay/viewer.html
  viewer_css=${CMAKE_CURRENT_SOURCE_DIR}/replay/viewer.css
  viewer_js=${CMAKE_CURRENT_SOURCE_DIR}/replay/viewer.js)
set(replay_deps)
foreach(entry IN LISTS replay_files)
  string(REGEX REPLACE "^[^=]*=" "" path "${entry}")
  list(APPEND replay_deps "${path}")
endforeach()
set(replay_assets ${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cpp)
add_custom_command(OUTPUT ${replay_assets}
  COMMAND ${CMAKE_COMMAND} -DOUT=${replay_assets} -DNAMESPACE=snakebot::report::replay_assets
          "-DENTRIES=${replay_files}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${replay_deps} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding three.js and the replay viewer"
  VERBATIM)

add_library(snakebot_report STATIC ${SNAKEBOT_REPORT_SOURCES} ${replay_assets})
# The simulation (worker) re-runs best genomes for Figure 6 and the robustness table.
target_link_libraries(snakebot_report PUBLIC snakebot_run_files snakebot_worker
  PRIVATE nlohmann_json::nlohmann_json)
snakebot_target_options(snakebot_report)
