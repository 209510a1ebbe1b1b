# Fortran 2008 module annsph_eos over the C interface (iso_c_binding), as a small static
# library plus its .mod file.
add_library(annsph_eos_fortran STATIC annsph_eos.f90)
set(ANNSPH_FORTRAN_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR}/mod CACHE INTERNAL "")
set(ANNSPH_FORTRAN_MODULE_INSTALL_DIR ${CMAKE_INSTALL_INCLUDEDIR}/annsph/fortran CACHE INTERNAL "")
set_target_properties(annsph_eos_fortran PROPERTIES Fortran_MODULE_DIRECTORY ${ANNSPH_FORTRAN_MODULE_DIR}
                      POSITION_INDEPENDENT_CODE ON EXPORT_NAME eos_fortran)
target_compile_options(annsph_eos_fortran PRIVATE -std=f2008 -Wall -Wextra)
target_include_directories(annsph_eos_fortran INTERFACE $<BUILD_INTERFACE:${ANNSPH_FORTRAN_MODULE_DIR}>
                           $<INSTALL_INTERFACE:${ANNSPH_FORTRAN_MODULE_INSTALL_DIR}>)
target_link_libraries(annsph_eos_fortran PUBLIC annsph_eos_shared)
add_library(annsph::eos_fortran ALIAS annsph_eos_fortran)
