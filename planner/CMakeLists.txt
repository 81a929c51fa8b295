add_subdirectory(core)        # regrasp::core       scene, robot, meshes, plan file
add_subdirectory(collision)   # regrasp::collision  Bullet collision world, ESDF
add_subdirectory(map)         # regrasp::map        grasp anchors, regrasp map, graph search
add_subdirectory(nlp)         # regrasp::nlp        trajectory NLPs (Ipopt), LGP skeleton search
add_subdirectory(planners)    # regrasp::planners   RMP, RMPfix, RMPfree, RND, RNDh
