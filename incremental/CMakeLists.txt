# The live mission state that absorbs changes.
# The forest includes CGAL, which needs -frounding-math; like core's
# Delaunay unit it is built apart so the flag stays off mission.cpp.
add_library(uavroute_incremental_cgal OBJECT forest.cpp)
uavroute_layer(uavroute_incremental_cgal core)
uavroute_layer(uavroute_incremental_cgal incremental)
target_link_libraries(uavroute_incremental_cgal PRIVATE CGAL::CGAL Eigen3::Eigen uavroute_warnings)
target_compile_features(uavroute_incremental_cgal PRIVATE cxx_std_20)
add_library(uavroute_incremental STATIC
  commands.cpp
  ct_forest.cpp
  forest_remove.cpp
  landing.cpp
  landing_order.cpp
  mission.cpp
  mission_cap.cpp
  mission_landing.cpp
  mission_plan.cpp
  mission_rebase.cpp
  mission_range.cpp
  mission_snapshot.cpp
  mission_verify.cpp
  mva_route.cpp
  plan_route.cpp
  plan_search.cpp
)
uavroute_layer(uavroute_incremental incremental)
target_link_libraries(uavroute_incremental
  PUBLIC uavroute_core
  PRIVATE uavroute_incremental_cgal uavroute_warnings)
