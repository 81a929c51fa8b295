# Pictures (cairo).
add_library(regrasp_viz
  viz/plan_picture.cpp
  viz/map_pictures.cpp
)
add_library(regrasp::viz ALIAS regrasp_viz)
target_include_directories(regrasp_viz PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(regrasp_viz PUBLIC regrasp::canvas regrasp::core regrasp::map PRIVATE $<BUILD_INTERFACE:regrasp::warnings>)

# Experiments (helper "bench"): maze sets, benchmark runner, tables and plots.
include(bench/sources.cmake)

# The `regrasp` command.
add_executable(regrasp
  cli/main.cpp
  cli/cmd_info.cpp
  cli/cmd_plan.cpp
  cli/watchdog.cpp
  cli/cmd_replay.cpp
  cli/cmd_map.cpp
  ${REGRASP_BENCH_CLI_SOURCES}
)
target_include_directories(regrasp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(regrasp PRIVATE regrasp::bench regrasp::planners regrasp::sim regrasp::viz regrasp::core CLI11::CLI11 regrasp::warnings)
# `build/regrasp`: the command sits at the top of the build folder, as the README and scripts use it.
set_target_properties(regrasp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
