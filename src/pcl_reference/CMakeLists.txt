# pcl::CropBox, the reference that tests and benchmarks compare the core with (never installed):
# a static library and aabb_body_filter._pcl_reference, written to AABB_PYTHON_DIR.
add_library(aabb_body_filter_pcl_reference STATIC pcl_reference.cpp)
set_target_properties(aabb_body_filter_pcl_reference PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(aabb_body_filter_pcl_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PCL_INCLUDE_DIRS})
target_link_libraries(aabb_body_filter_pcl_reference PUBLIC aabb_body_filter_core ${PCL_LIBRARIES})
pybind11_add_module(_pcl_reference module.cpp)
target_link_libraries(_pcl_reference PRIVATE aabb_body_filter_pcl_reference)
set_target_properties(_pcl_reference PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${AABB_PYTHON_DIR})
target_include_directories(_pcl_reference PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
