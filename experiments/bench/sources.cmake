# regrasp::bench (owned by helper "bench"): maze set generator, benchmark runner, tables, Fig. 5,
# OMPL benchmark log. Included from experiments/CMakeLists.txt.
add_library(regrasp_bench
  ${CMAKE_CURRENT_LIST_DIR}/scene_emit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/maze_gen.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_families.cpp
  ${CMAKE_CURRENT_LIST_DIR}/family_grids.cpp
  ${CMAKE_CURRENT_LIST_DIR}/family_slot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/movable_families.cpp
  ${CMAKE_CURRENT_LIST_DIR}/movable_reference.cpp
  ${CMAKE_CURRENT_LIST_DIR}/orientation_families.cpp
  ${CMAKE_CURRENT_LIST_DIR}/orientation_reference.cpp
  ${CMAKE_CURRENT_LIST_DIR}/regrasp_reference.cpp
  ${CMAKE_CURRENT_LIST_DIR}/yawed_families.cpp
  ${CMAKE_CURRENT_LIST_DIR}/results.cpp
  ${CMAKE_CURRENT_LIST_DIR}/runner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/suites.cpp
  ${CMAKE_CURRENT_LIST_DIR}/report.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plots.cpp
  ${CMAKE_CURRENT_LIST_DIR}/generality_report.cpp
)
add_library(regrasp::bench ALIAS regrasp_bench)
target_include_directories(regrasp_bench PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(regrasp_bench PUBLIC regrasp::map regrasp::viz regrasp::core nlohmann_json::nlohmann_json
  PRIVATE regrasp::planners yaml-cpp regrasp::warnings)
# Fallback location of scenes/ and experiments/paper_numbers.json when not run from the project root.
target_compile_definitions(regrasp_bench PRIVATE REGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The bench subcommands of the `regrasp` executable.
set(REGRASP_BENCH_CLI_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/../cli/cmd_mazes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../cli/cmd_scenes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/../cli/cmd_bench.cpp
)
