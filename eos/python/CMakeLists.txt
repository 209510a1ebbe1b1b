# Python module annsph (pybind11) over the shared library. Built into build/python (import it
# with PYTHONPATH=build/python) and installed to ANNSPH_PYTHON_INSTALL_DIR under the prefix.
pybind11_add_module(annsph_python MODULE annsph_module.cpp)
target_link_libraries(annsph_python PRIVATE annsph_eos_shared)
set_target_properties(annsph_python PROPERTIES OUTPUT_NAME annsph LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
# From <prefix>/lib/pythonX.Y/site-packages back to <prefix>/lib.
file(RELATIVE_PATH _py_to_lib /${ANNSPH_PYTHON_INSTALL_DIR} /${CMAKE_INSTALL_LIBDIR})
set_target_properties(annsph_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_py_to_lib}")
install(TARGETS annsph_python LIBRARY DESTINATION ${ANNSPH_PYTHON_INSTALL_DIR})
