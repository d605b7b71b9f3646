# The ROS-free core (Eigen only), its Python module `aabb_body_filter._core` and, when PCL is there,
# the pcl::CropBox reference of tests and benchmarks (`_pcl_reference`, never installed). Shared by
# the catkin build and the core-only build (AABB_CORE_ONLY, tools/check_compat.sh).
function(add_core_targets python_dir)
  add_library(aabb_body_filter_core
    src/core/aabb_check.cpp
    src/core/box.cpp
    src/core/box_history.cpp
    src/core/cloud_layout.cpp
    src/core/crop.cpp
    src/core/field_range.cpp
    src/core/filter_config.cpp
    src/core/filter_counters.cpp
    src/core/filter_session.cpp
    src/core/params.cpp
    src/core/publisher_config.cpp
    src/core/publisher_counters.cpp
    src/core/scan_filter.cpp
    src/core/time_jump.cpp)
  set_target_properties(aabb_body_filter_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(aabb_body_filter_core PUBLIC include ${EIGEN3_INCLUDE_DIR})

  pybind11_add_module(_core src/python/core_module.cpp src/python/session_bindings.cpp)
  target_link_libraries(_core PRIVATE aabb_body_filter_core)
  set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${python_dir})

  if(PCL_FOUND)
    add_library(aabb_body_filter_pcl_reference STATIC src/pcl_reference/pcl_reference.cpp)
    set_target_properties(aabb_body_filter_pcl_reference PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_include_directories(aabb_body_filter_pcl_reference PUBLIC src/pcl_reference ${PCL_INCLUDE_DIRS})
    target_link_libraries(aabb_body_filter_pcl_reference PUBLIC aabb_body_filter_core ${PCL_LIBRARIES})
    pybind11_add_module(_pcl_reference src/pcl_reference/module.cpp)
    target_link_libraries(_pcl_reference PRIVATE aabb_body_filter_pcl_reference)
    set_target_properties(_pcl_reference PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${python_dir})
  endif()
endfunction()

# Python and pybind11. pybind11 >= 2.6 takes its Python from whichever FindPython ran before it
# (catkin runs one on Debian 13): with CMake >= 3.18 find the interpreter and its module headers
# first. CMake 3.16 (Ubuntu 20.04) has no Development.Module, and pybind11 2.4 (Ubuntu's
# pybind11-dev) finds Python itself from PYTHON_EXECUTABLE. A pybind11 installed by pip before 2.6
# has headers and no CMake package: then modules are built from its headers and the interpreter's.
macro(find_python_and_pybind11)
  if(PYTHON_EXECUTABLE)
    set(Python_EXECUTABLE ${PYTHON_EXECUTABLE})
  endif()
  if(NOT CMAKE_VERSION VERSION_LESS 3.18)
    find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
  endif()
  find_package(pybind11 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    execute_process(
      COMMAND ${PYTHON_EXECUTABLE} -c
        "import pybind11, sysconfig; print(pybind11.get_include()); print(sysconfig.get_paths()['include']); print(sysconfig.get_config_var('EXT_SUFFIX'))"
      OUTPUT_VARIABLE _pybind11_python OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _pybind11_status)
    if(NOT _pybind11_status EQUAL 0)
      message(FATAL_ERROR "pybind11 not found: install pybind11-dev (or pip's pybind11 for ${PYTHON_EXECUTABLE})")
    endif()
    string(REPLACE "\n" ";" _pybind11_python "${_pybind11_python}")
    list(GET _pybind11_python 0 PYBIND11_HEADERS)
    list(GET _pybind11_python 1 PYBIND11_PYTHON_HEADERS)
    list(GET _pybind11_python 2 PYBIND11_MODULE_SUFFIX)
    message(STATUS "pybind11 headers from pip: ${PYBIND11_HEADERS} (Python headers ${PYBIND11_PYTHON_HEADERS})")
    function(pybind11_add_module name)
      add_library(${name} MODULE ${ARGN})
      target_include_directories(${name} SYSTEM PRIVATE ${PYBIND11_HEADERS} ${PYBIND11_PYTHON_HEADERS})
      set_target_properties(${name} PROPERTIES PREFIX "" SUFFIX "${PYBIND11_MODULE_SUFFIX}"
                            CXX_VISIBILITY_PRESET hidden)
    endfunction()
  endif()
endmacro()
