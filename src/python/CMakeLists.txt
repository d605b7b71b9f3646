# aabb_body_filter._core, written to AABB_PYTHON_DIR.
pybind11_add_module(_core core_module.cpp node_bindings.cpp param_bindings.cpp session_bindings.cpp shape_bindings.cpp)
target_link_libraries(_core PRIVATE aabb_body_filter_core)
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${AABB_PYTHON_DIR})
target_include_directories(_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
