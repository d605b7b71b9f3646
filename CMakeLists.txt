cmake_minimum_required(VERSION 3.16)
project(aabb_body_filter)

include(cmake/compile_settings.cmake)
include(cmake/python_and_pybind11.cmake)

find_package(catkin REQUIRED COMPONENTS
  message_generation std_msgs geometry_msgs shape_msgs sensor_msgs roscpp rviz pluginlib
  nodelet tf2 tf2_msgs tf2_ros tf2_eigen diagnostic_updater pcl_conversions dynamic_reconfigure)
find_package(Eigen3 REQUIRED)
find_package(PCL REQUIRED COMPONENTS common filters)  # ~crop_engine pcl, and the benchmarks' baseline
find_package(assimp REQUIRED)  # meshes, as rviz reads them
find_python_and_pybind11()

catkin_python_setup()
add_message_files(FILES AABB.msg AABBArray.msg LinkAABB.msg BodyShape.msg BodyShapes.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs shape_msgs)
# What a user tunes while the nodes run: aabb_body_filter.cfg and <aabb_body_filter/*Config.h>.
generate_dynamic_reconfigure_options(cfg/BodyFilter.cfg cfg/AabbPublisher.cfg)

# The core's headers include Eigen: a package that uses them gets its include path too.
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES aabb_body_filter_core
  CATKIN_DEPENDS message_runtime std_msgs geometry_msgs shape_msgs sensor_msgs dynamic_reconfigure
  DEPENDS EIGEN3)

# The core, `aabb_body_filter._core` and `_mesh` (meshes through assimp), beside the generated messages.
set(AABB_PYTHON_DIR ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_PYTHON_DESTINATION})
add_subdirectory(src/core)
add_subdirectory(src/python)
add_subdirectory(src/core_testing)
add_subdirectory(src/mesh)

# tf2 for many frames at once (ROS glue): aabb_body_filter._tf.
pybind11_add_module(_tf src/ros_glue/tf_module.cpp src/ros_glue/tf_intake.cpp)
target_include_directories(_tf SYSTEM PRIVATE ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})
target_include_directories(_tf PRIVATE include src)
target_link_libraries(_tf PRIVATE aabb_body_filter_core ${tf2_LIBRARIES} ${roscpp_serialization_LIBRARIES}
  ${rostime_LIBRARIES})
set_target_properties(_tf PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_PYTHON_DESTINATION})

# Body messages from their serialized bytes into a session (ROS glue): aabb_body_filter._body_messages.
pybind11_add_module(_body_messages src/ros_glue/body_messages_module.cpp src/ros_glue/message_writers.cpp)
target_include_directories(_body_messages SYSTEM PRIVATE ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})
target_include_directories(_body_messages PRIVATE include src)
target_link_libraries(_body_messages PRIVATE aabb_body_filter_core ${roscpp_serialization_LIBRARIES} ${rostime_LIBRARIES})
add_dependencies(_body_messages ${PROJECT_NAME}_generate_messages_cpp)
set_target_properties(_body_messages PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_PYTHON_DESTINATION})

# Nodelet: ROS glue around the same core.
add_library(aabb_body_filter_nodelet src/nodelet/body_filter_nodelet.cpp src/nodelet/tf_listener.cpp
  src/ros_glue/tf_intake.cpp)
target_include_directories(aabb_body_filter_nodelet PRIVATE include src)
target_include_directories(aabb_body_filter_nodelet SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(aabb_body_filter_nodelet aabb_body_filter_core ${catkin_LIBRARIES})
add_dependencies(aabb_body_filter_nodelet ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)

# rviz display (OGRE, and the Qt that rviz itself was built with: Qt 5 on Debian 12, Qt 6 on 13).
if(rviz_QT_VERSION VERSION_GREATER_EQUAL 6)
  find_package(Qt6 REQUIRED COMPONENTS Widgets)
  set(QT_WIDGETS Qt6::Widgets)
else()
  find_package(Qt5 REQUIRED COMPONENTS Widgets)
  set(QT_WIDGETS Qt5::Widgets)
endif()
set(CMAKE_AUTOMOC ON)
add_library(aabb_body_filter_rviz
  rviz_plugin/aabb_display.hpp rviz_plugin/aabb_display.cpp
  rviz_plugin/aabb_array_display.hpp rviz_plugin/aabb_array_display.cpp
  rviz_plugin/boxes_view.hpp rviz_plugin/boxes_view.cpp
  rviz_plugin/body_shapes_display.hpp rviz_plugin/body_shapes_display.cpp
  rviz_plugin/shape_visual.hpp rviz_plugin/shape_visual.cpp)
target_include_directories(aabb_body_filter_rviz PRIVATE include src .)
target_include_directories(aabb_body_filter_rviz SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(aabb_body_filter_rviz aabb_body_filter_core ${catkin_LIBRARIES} ${QT_WIDGETS})
add_dependencies(aabb_body_filter_rviz ${PROJECT_NAME}_generate_messages_cpp)
set(CMAKE_AUTOMOC OFF)

catkin_install_python(PROGRAMS
  scripts/aabb_publisher scripts/body_filter scripts/demo_report scripts/filter_bag scripts/hexapod_gait scripts/simulated_lidar
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS aabb_body_filter_core aabb_body_filter_rviz aabb_body_filter_nodelet
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
# (pybind11_add_module makes these targets; catkin_lint does not know it)
#catkin_lint: ignore_once undefined_target
install(TARGETS _core _tf _mesh _body_messages LIBRARY DESTINATION ${CATKIN_PACKAGE_PYTHON_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config urdf rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES rviz_plugin/plugin_description.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/rviz_plugin)
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# Benchmarks (make bench).
add_executable(bench_core bench/bench_core.cpp)
target_include_directories(bench_core PRIVATE src)
target_include_directories(bench_core SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(bench_core aabb_body_filter_core ${PCL_COMMON_LIBRARIES} ${PCL_FILTERS_LIBRARIES})
set_target_properties(bench_core PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

add_library(aabb_body_filter_bench_nodelets bench/bench_nodelets.cpp)
target_include_directories(aabb_body_filter_bench_nodelets SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_include_directories(aabb_body_filter_bench_nodelets SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(aabb_body_filter_bench_nodelets aabb_body_filter_core ${PCL_COMMON_LIBRARIES} ${PCL_FILTERS_LIBRARIES}
  ${catkin_LIBRARIES})
add_dependencies(aabb_body_filter_bench_nodelets ${PROJECT_NAME}_generate_messages_cpp)

# `catkin_make run_tests` in a workspace runs the pytest suite (catkin has no pytest helper: a
# run_tests target of its own, junit output beside the rostests') and every rostest in tests/, found
# by a glob so that the list cannot drift from the files (rviz_display.test needs a display: run
# under xvfb-run where there is none).
if(CATKIN_ENABLE_TESTING)
  set(PYTEST_RESULTS ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME})
  catkin_run_tests_target("pytest" "tests" "pytest-tests.xml"
    COMMAND "${CMAKE_COMMAND} -E make_directory ${PYTEST_RESULTS}"
            "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests --junitxml=${PYTEST_RESULTS}/pytest-tests.xml"
    DEPENDENCIES _core _core_testing _tf _mesh _body_messages ${PROJECT_NAME}_generate_messages_py ${PROJECT_NAME}_gencfg
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  find_package(rostest QUIET)
  if(rostest_FOUND)
    file(GLOB ROSTEST_FILES CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/*.test)
    foreach(test_file ${ROSTEST_FILES})
      add_rostest(${test_file})
    endforeach()
  endif()
endif()

# The core's own tests (gtest), one file per unit: `make test` runs them, and again under the
# sanitizers (tools/run_sanitizers.sh); `catkin_make run_tests` too.
if(CATKIN_ENABLE_TESTING)
  file(GLOB CORE_TEST_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/core/test_*.cpp)
  catkin_add_gtest(core_tests ${CORE_TEST_FILES})
  if(TARGET core_tests)
    target_link_libraries(core_tests aabb_body_filter_core ${GTEST_MAIN_LIBRARIES})
  endif()
endif()
