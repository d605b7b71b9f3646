# pybind11_add_module for a pybind11 without a CMake package (a pip install before 2.6): a module
# built from PYBIND11_HEADERS and the interpreter's headers. Included by find_python_and_pybind11
# (python_and_pybind11.cmake) rather than written inside its macro, where ${ARGN} would be the
# macro's own arguments and every module would get no sources.
function(pybind11_add_module name)
  add_library(${name} MODULE ${ARGN})
  target_include_directories(${name} SYSTEM PRIVATE ${PYBIND11_HEADERS} ${PYBIND11_PYTHON_HEADERS})
  set_target_properties(${name} PROPERTIES PREFIX "" SUFFIX "${PYBIND11_MODULE_SUFFIX}" CXX_VISIBILITY_PRESET hidden)
endfunction()
