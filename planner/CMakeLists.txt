add_subdirectory(core)        # regrasp::core       scene, robot, meshes, plan file
add_subdirectory(viz)         # regrasp::canvas     the drawing surface of every picture (cairo)
add_subdirectory(collision)   # regrasp::collision  Bullet collision world, ESDF
add_subdirectory(map)         # regrasp::map        grasp anchors, regrasp map, graph search
add_subdirectory(nlp)         # regrasp::nlp        trajectory NLPs (Ipopt), LGP skeleton search
add_subdirectory(planners)    # regrasp::planners   RMP, RMPfix, RMPfree, RND, RNDh

# regrasp::planner: everything above in one target (what `find_package(regrasp)` users link).
add_library(regrasp_planner INTERFACE)
add_library(regrasp::planner ALIAS regrasp_planner)
target_link_libraries(regrasp_planner INTERFACE regrasp::planners)
