# regrasp::se2map: the regrasp map in SE(2) (yaw bins, turn links, search over (bin, area, grasp)).
add_library(regrasp_se2map
  turn_sweep.cpp
  se2_map.cpp
  se2_steps.cpp
  se2_state.cpp
)
add_library(regrasp::se2map ALIAS regrasp_se2map)
target_include_directories(regrasp_se2map PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/planner>)
target_link_libraries(regrasp_se2map
  PUBLIC regrasp::map
  PRIVATE $<BUILD_INTERFACE:regrasp::warnings>)
