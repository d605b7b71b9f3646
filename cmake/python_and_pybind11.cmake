# Python and pybind11 (find_python_and_pybind11). pybind11 >= 2.6 takes its Python from whichever FindPython ran before it
# (catkin runs one on Debian 13): with CMake >= 3.18 find the interpreter and its module headers
# first. CMake 3.16 (Ubuntu 20.04) has no Development.Module, and pybind11 2.4 (Ubuntu's
# pybind11-dev) finds Python itself from PYTHON_EXECUTABLE. A pybind11 installed by pip before 2.6
# has headers and no CMake package: then modules are built from its headers and the interpreter's.
set(AABB_CMAKE_DIR ${CMAKE_CURRENT_LIST_DIR})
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
    include(${AABB_CMAKE_DIR}/pybind11_from_headers.cmake)
  endif()
endmacro()
