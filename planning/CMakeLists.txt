# rrrt::planning, one folder a concept, each on the ones below it:
#   base/           the planner interface: status, result, termination, parameters
#   space/          SE(3) under DISP: sampling, interpolation, seeded random numbers
#   nearest/        nearest neighbours under DISP
#   certification/  motions and paths checked and certified (the local planner)
#   retraction/     the retraction step: contact-space search, its small QP, twists
#   planners/       the tree planners (RRT, RRRT, bidirectional), the portfolio
#   planner_factory a planner by name
#   ompl/           the OMPL bridge (its own library, rrrt::ompl)
add_library(rrrt_planning
  base/metered_backend.cpp
  base/parameter_set.cpp
  base/planner_result.cpp
  base/planner_status.cpp
  base/termination.cpp
  space/interpolation.cpp
  space/random.cpp
  space/se3_space.cpp
  nearest/brute_force_nearest.cpp
  nearest/disp_kd_tree.cpp
  certification/background_certifier.cpp
  certification/certification_order.cpp
  certification/local_planner.cpp
  certification/motion_certifier.cpp
  certification/path_certification.cpp
  certification/path_check.cpp
  retraction/contact_space_search.cpp
  retraction/retraction.cpp
  retraction/small_qp.cpp
  retraction/twist.cpp
  planners/active_tree_host.cpp
  planners/background_feed.cpp
  planners/join_certification.cpp
  planners/path_shortcut.cpp
  planners/portfolio_planner.cpp
  planners/portfolio_race.cpp
  planners/ranged_rrt.cpp
  planners/retraction_extension.cpp
  planners/standard_extension.cpp
  planners/tree_growth.cpp
  planners/tree_joins.cpp
  planners/tree_planner.cpp
  planners/tree_planner_setup.cpp
  planners/tree_pruning.cpp
  planners/tree_query_check.cpp
  planners/tree_result.cpp
  planner_factory.cpp)
add_library(rrrt::planning ALIAS rrrt_planning)
rrrt_target_defaults(rrrt_planning)
target_include_directories(rrrt_planning PUBLIC $<BUILD_INTERFACE:${RRRT_INCLUDE_ROOT}>)
target_link_libraries(rrrt_planning PUBLIC rrrt_geometry)

# rrrt::ompl: the OMPL bridge (the only code that includes OMPL). Its headers
# include OMPL, so it links OMPL publicly (in the build; the installed package
# takes OMPL's paths from OMPL's own config, see cmake/rrrtConfig.cmake.in).
if(RRRT_WITH_OMPL)
  add_library(rrrt_ompl
    ompl/ompl_bridge.cpp
    ompl/ompl_planner.cpp
    ompl/omplapp_setup.cpp
    ompl/rrrt_as_ompl_planner.cpp)
  add_library(rrrt::ompl ALIAS rrrt_ompl)
  rrrt_target_defaults(rrrt_ompl)
  target_include_directories(rrrt_ompl SYSTEM PUBLIC "$<BUILD_INTERFACE:${OMPL_INCLUDE_DIRS}>")
  target_link_libraries(rrrt_ompl PUBLIC rrrt_planning "$<BUILD_INTERFACE:${OMPL_LIBRARIES}>")
endif()
