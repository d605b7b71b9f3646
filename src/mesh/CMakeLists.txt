# aabb_body_filter._mesh (assimp and qhull, ROS-free), written to AABB_PYTHON_DIR.
find_library(QHULL_LIBRARY NAMES qhull_r)  # Debian's and Ubuntu's libqhull-dev
if(NOT QHULL_LIBRARY)
  message(FATAL_ERROR "qhull (reentrant, libqhull_r) not found: install libqhull-dev")
endif()
pybind11_add_module(_mesh convex_hull.cpp mesh_bounds.cpp mesh_module.cpp)
target_include_directories(_mesh SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR} ${ASSIMP_INCLUDE_DIRS})
target_link_libraries(_mesh PRIVATE ${ASSIMP_LIBRARIES} ${QHULL_LIBRARY})
set_target_properties(_mesh PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${AABB_PYTHON_DIR})
