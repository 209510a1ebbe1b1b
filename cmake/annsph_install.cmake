# cmake --install: the EOS library (shared and static), its public headers, the executables,
# the CMake package annsph (annsph::eos) and pkg-config's annsph.pc. Only the C interface and
# the header-only C++ type over it are public headers; the solver, md and trainer are programs.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(_annsph_targets annsph_eos_shared annsph_eos_static)
if(TARGET annsph_eos_fortran)
  list(APPEND _annsph_targets annsph_eos_fortran)
  install(DIRECTORY ${ANNSPH_FORTRAN_MODULE_DIR}/ DESTINATION ${ANNSPH_FORTRAN_MODULE_INSTALL_DIR}
          FILES_MATCHING PATTERN "*.mod")
endif()
install(TARGETS ${_annsph_targets} EXPORT annsphTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Development
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_SOURCE_DIR}/eos/capi/include/annsph/eos.h ${CMAKE_SOURCE_DIR}/eos/capi/include/annsph/eos.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/annsph)

foreach(exe eos-query eos-bench eos-capi-bench eos-train md-isotherms sph-taylor sph-bench)
  if(TARGET ${exe})
    install(TARGETS ${exe} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()

if(NOT ANNSPH_PYTHON_INSTALL_DIR)
  set(ANNSPH_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/site-packages)
endif()
set(_cmakedir ${CMAKE_INSTALL_LIBDIR}/cmake/annsph)
install(EXPORT annsphTargets NAMESPACE annsph:: DESTINATION ${_cmakedir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/annsphConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/annsphConfig.cmake INSTALL_DESTINATION ${_cmakedir})
# 0.x: minor versions may break the ABI, so only the same minor version is compatible.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/annsphConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/annsphConfig.cmake ${CMAKE_BINARY_DIR}/annsphConfigVersion.cmake
        DESTINATION ${_cmakedir})

# pkg-config: the prefix is fixed at install time (install(CODE) sees the --prefix given).
install(CODE "
  set(CMAKE_INSTALL_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
  set(CMAKE_INSTALL_LIBDIR \"${CMAKE_INSTALL_LIBDIR}\")
  set(CMAKE_INSTALL_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}\")
  set(PROJECT_VERSION \"${PROJECT_VERSION}\")
  configure_file(\"${CMAKE_CURRENT_LIST_DIR}/annsph.pc.in\" \"${CMAKE_BINARY_DIR}/annsph.pc.install\" @ONLY)
  file(INSTALL \"${CMAKE_BINARY_DIR}/annsph.pc.install\" DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig\"
       RENAME annsph.pc)
")
