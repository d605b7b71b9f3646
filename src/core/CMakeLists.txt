# The ROS-free core: Eigen, and PCL's filters for ~crop_engine pcl (kept out of its public headers).
add_library(aabb_body_filter_core
  aabb_check.cpp
  box.cpp
  box_footprint.cpp
  body_motion.cpp
  body_store.cpp
  box_history.cpp
  cloud_layout.cpp
  crop.cpp
  stride_boxes.cpp
  sure_hit.cpp
  far_side.cpp
  field_range.cpp
  hull_clip.cpp
  filter_config.cpp
  filter_counters.cpp
  filter_plan.cpp
  filter_session.cpp
  params.cpp
  part_shape.cpp
  shape_description.cpp
  shape_poser.cpp
  pcl_crop_box.cpp
  publisher_config.cpp
  publisher_counters.cpp
  ray_test.cpp
  rotation.cpp
  scan_filter.cpp
  sweep_span.cpp
  time_jump.cpp
  unknown_params.cpp)
set_target_properties(aabb_body_filter_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(aabb_body_filter_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../../include ${EIGEN3_INCLUDE_DIR})
target_include_directories(aabb_body_filter_core SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(aabb_body_filter_core PRIVATE ${PCL_COMMON_LIBRARIES} ${PCL_FILTERS_LIBRARIES})
# calls between the core's own functions need not go through the PLT: none is meant to be interposed
target_compile_options(aabb_body_filter_core PRIVATE -fno-semantic-interposition)
