# regrasp::map: grasp anchors (Ipopt + k-means), feasibility scores, regrasp map, graph search.
add_library(regrasp_map
  grasps.cpp
  body_grasps.cpp
  grasp_cache.cpp
  feasibility.cpp
  regrasp_map.cpp
  graph_search.cpp
  regrasp_plans.cpp
)
add_library(regrasp::map ALIAS regrasp_map)
target_include_directories(regrasp_map PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/planner>)
target_link_libraries(regrasp_map
  PUBLIC regrasp::collision PkgConfig::IPOPT Threads::Threads
  PRIVATE $<BUILD_INTERFACE:regrasp::warnings>)
add_subdirectory(se2)
