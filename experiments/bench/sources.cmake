# regrasp::bench (owned by helper "bench"): maze set generator, benchmark runner, tables, Fig. 5,
# OMPL benchmark log. Included from experiments/CMakeLists.txt.
add_library(regrasp_bench
  ${CMAKE_CURRENT_LIST_DIR}/maze_gen.cpp
)
add_library(regrasp::bench ALIAS regrasp_bench)
target_include_directories(regrasp_bench PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(regrasp_bench PUBLIC regrasp::map regrasp::viz regrasp::core nlohmann_json::nlohmann_json
  PRIVATE regrasp::warnings)

# The bench subcommands of the `regrasp` executable.
set(REGRASP_BENCH_CLI_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/../cli/cmd_mazes.cpp
)
