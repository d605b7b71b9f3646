# Only the ROS-free core and its Python module, without catkin or ROS: tools/check_compat.sh builds
# it with Ubuntu 20.04's CMake, pybind11 and Python. aabb_body_filter._core, _mesh (and, when PCL is
# there, _pcl_reference) land in <build>/python/aabb_body_filter.
cmake_minimum_required(VERSION 3.16)
project(aabb_body_filter_core_only CXX)
get_filename_component(PACKAGE_ROOT ../.. ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
include(${PACKAGE_ROOT}/cmake/compile_settings.cmake)
include(${PACKAGE_ROOT}/cmake/python_and_pybind11.cmake)
find_package(Eigen3 REQUIRED)
find_package(assimp REQUIRED)
find_package(PCL QUIET COMPONENTS common filters)
find_python_and_pybind11()
set(AABB_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/aabb_body_filter)
add_subdirectory(${PACKAGE_ROOT}/src/core core)
add_subdirectory(${PACKAGE_ROOT}/src/python python)
add_subdirectory(${PACKAGE_ROOT}/src/mesh mesh)
if(PCL_FOUND)
  add_subdirectory(${PACKAGE_ROOT}/src/pcl_reference pcl_reference)
endif()
