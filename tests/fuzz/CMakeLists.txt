# libFuzzer targets, built with -DSNAKEBOT_FUZZ=ON and clang (scripts/fuzz.sh builds them in
# build-fuzz/ with clang++-14 and runs them for a bounded time).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SNAKEBOT_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

# The reader's sources are compiled into the target itself rather than linked from
# snakebot_common, so that they carry libFuzzer's coverage instrumentation (and MPI stays out).
set(SNAKEBOT_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer -g)
add_executable(genome_reader_fuzz genome_reader_fuzz.cpp
  ${PROJECT_SOURCE_DIR}/common/genome/genome_xml.cpp
  ${PROJECT_SOURCE_DIR}/common/genome/genome_rules.cpp
  ${PROJECT_SOURCE_DIR}/common/genome/genome.cpp
  ${PROJECT_SOURCE_DIR}/common/base/errors.cpp
  ${PROJECT_SOURCE_DIR}/common/genome/infix.cpp
  ${PROJECT_SOURCE_DIR}/common/base/text_file.cpp
  ${PROJECT_SOURCE_DIR}/common/genome/tree_eval.cpp)
target_include_directories(genome_reader_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(genome_reader_fuzz PRIVATE pugixml::pugixml Eigen3::Eigen)
target_compile_options(genome_reader_fuzz PRIVATE ${SNAKEBOT_FUZZ_FLAGS})
target_link_options(genome_reader_fuzz PRIVATE ${SNAKEBOT_FUZZ_FLAGS})
snakebot_target_options(genome_reader_fuzz)
