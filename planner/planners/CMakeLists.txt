add_library(regrasp_planners
  planner.cpp
  planner_util.cpp
  final_turn.cpp
  search_tree.cpp
  rmp.cpp
  regrasp_walks.cpp
  rnd.cpp
  object_reachability.cpp
  plan_record.cpp
  blockers.cpp
  blockers/subproblems.cpp
  blockers/namo_moves.cpp
  blockers/escape_moves.cpp
  blockers/parking.cpp
  route_blockers.cpp
  escape.cpp
  namo/namo_search.cpp
  namo/grid_model.cpp
  shortcut.cpp
  goals.cpp
  se2_refine.cpp
)
add_library(regrasp::planners ALIAS regrasp_planners)
target_include_directories(regrasp_planners PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/planner>)
target_link_libraries(regrasp_planners PUBLIC regrasp::map regrasp::se2map regrasp::nlp PRIVATE $<BUILD_INTERFACE:regrasp::warnings>)
