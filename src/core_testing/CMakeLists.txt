# aabb_body_filter._core_testing, the Python tests' helpers (never installed), written to AABB_PYTHON_DIR.
pybind11_add_module(_core_testing module.cpp)
target_link_libraries(_core_testing PRIVATE aabb_body_filter_core)
set_target_properties(_core_testing PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${AABB_PYTHON_DIR})
