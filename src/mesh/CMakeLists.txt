# aabb_body_filter._mesh (assimp, ROS-free), written to AABB_PYTHON_DIR.
pybind11_add_module(_mesh mesh_bounds.cpp mesh_module.cpp)
target_include_directories(_mesh SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR} ${ASSIMP_INCLUDE_DIRS})
target_link_libraries(_mesh PRIVATE ${ASSIMP_LIBRARIES})
set_target_properties(_mesh PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${AABB_PYTHON_DIR})
