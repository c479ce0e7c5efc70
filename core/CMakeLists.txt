# uavroute_core: values and pure algorithms. No I/O, no JSON, no sockets.
add_library(uavroute_core STATIC
  error.cpp
  geometry.cpp
  dubins.cpp
  mst.cpp
  delaunay.cpp
  tour.cpp
  held_karp.cpp
  lemon_matching.cpp
  problem.cpp
  routing.cpp
  local_search.cpp
  headings.cpp
)
# LEMON 1.3 needs std::allocator::construct, which C++20 removed: its one
# translation unit is C++17 (the later -std flag wins).
set_source_files_properties(lemon_matching.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
target_include_directories(uavroute_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavroute_core
  PUBLIC Eigen3::Eigen
  PRIVATE CGAL::CGAL lemon::lemon uavroute_warnings)
target_compile_features(uavroute_core PUBLIC cxx_std_20)
# Math functions never set errno here (inputs are checked first), so sqrt and
# friends can compile to single instructions on the hot paths.
target_compile_options(uavroute_core PRIVATE -fno-math-errno)
