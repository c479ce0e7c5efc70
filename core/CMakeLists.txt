# uavroute_core: values and pure algorithms. No I/O, no JSON, no sockets.
add_library(uavroute_core STATIC
  error.cpp
  checks.cpp
  geometry.cpp
  dubins_path.cpp
  dubins_shortest.cpp
  dubins_baseline.cpp
  dubins_to_point.cpp
  mst.cpp
  tour.cpp
  held_karp.cpp
  lemon_matching.cpp
  problem.cpp
  route_build.cpp
  tsp.cpp
  rap.cpp
  gmtsp.cpp
  mdmtsp.cpp
  sdtsp.cpp
  best.cpp
  matroid_intersection.cpp
  common_basis.cpp
  common_basis_search.cpp
  constrained_forest.cpp
  cf_geometry.cpp
  constrained_forest_repair.cpp
  constrained_forest_local.cpp
  cf_local_certificate.cpp
  cf_local_index.cpp
  cf_local_rejoin.cpp
  cf_local_walk.cpp
  degree_constrained_mst.cpp
  perfect_matching.cpp
  local_search.cpp
  headings.cpp
  nearest.cpp
  search_instance.cpp
  tour_search.cpp
  forest_bound.cpp
  fleet_plan.cpp
  fleet_search.cpp
  fleet_exchange.cpp
  ruin_recreate.cpp
  fleet_anneal.cpp
  route_flight.cpp
  optimiser.cpp
  dubins_moves.cpp
  best_search.cpp
  fleet_best.cpp
  geo_frame.cpp
  leg_geometry.cpp
)
# LEMON 1.3 needs std::allocator::construct, which C++20 removed: its one
# translation unit is C++17 (the later -std flag wins).
set_source_files_properties(lemon_matching.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
# CGAL needs -frounding-math (its interval arithmetic changes the rounding
# mode), which also stops the compiler folding constants such as 1.0 / 120:
# the one translation unit that includes CGAL is built apart, so the flag
# stays off the hot geometry (Dubins, tours, local search).
add_library(uavroute_core_cgal OBJECT delaunay.cpp)
uavroute_layer(uavroute_core_cgal core)
target_link_libraries(uavroute_core_cgal PRIVATE CGAL::CGAL Eigen3::Eigen uavroute_warnings)
target_compile_features(uavroute_core_cgal PRIVATE cxx_std_20)
target_compile_options(uavroute_core_cgal PRIVATE -fno-math-errno)
uavroute_layer(uavroute_core core)
target_link_libraries(uavroute_core
  PUBLIC Eigen3::Eigen
  PRIVATE uavroute_core_cgal PkgConfig::GeographicLib lemon::lemon uavroute_warnings)
target_compile_features(uavroute_core PUBLIC cxx_std_20)
# Math functions never set errno here (inputs are checked first), so sqrt and
# friends can compile to single instructions on the hot paths.
target_compile_options(uavroute_core PRIVATE -fno-math-errno)
