# The live mission state that absorbs changes.
add_library(uavroute_incremental STATIC
  forest.cpp
  mission.cpp
)
target_include_directories(uavroute_incremental PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uavroute_incremental PUBLIC uavroute_core PRIVATE CGAL::CGAL uavroute_warnings)
