# regrasp::nlp  trajectory NLPs (Ipopt TNLP), grid-path initialisation, LGP skeleton search (MBTS).
add_library(regrasp_nlp
  trajectory_nlp.cpp
  trajectory_nlp_yaw.cpp
  obstacle_hinges.cpp
  tnlp_base.cpp
  grid_path.cpp
  phases.cpp
  segment_solve.cpp
  solve_lgp.cpp
  use_grasp.cpp
  turning.cpp
)
add_library(regrasp::nlp ALIAS regrasp_nlp)
target_include_directories(regrasp_nlp PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/planner>)
target_link_libraries(regrasp_nlp
  PUBLIC regrasp::collision PkgConfig::IPOPT
  PRIVATE $<BUILD_INTERFACE:regrasp::warnings>)
