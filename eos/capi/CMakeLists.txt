# The EOS as a library other codes link: the C interface annsph/eos.h (and the header-only C++
# type annsph/eos.hpp over it), built shared (versioned SONAME, only annsph_eos_* exported, so
# Eigen, nlohmann-json and HDF5 never reach a user) and static (self-contained: the EOS and
# common objects are inside the archive).
set(ANNSPH_EOS_SOVERSION 0 CACHE INTERNAL "ABI version of libannsph_eos.so")

# Both libraries are made of the same objects, so they must all be position independent.
set_target_properties(annsph_eos annsph_common PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(annsph_eos_capi OBJECT src/status.cpp src/handles.cpp src/open_close.cpp src/forward.cpp src/inverse.cpp)
target_include_directories(annsph_eos_capi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(annsph_eos_capi PRIVATE annsph_eos)
set_target_properties(annsph_eos_capi PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(_capi_includes $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

add_library(annsph_eos_shared SHARED $<TARGET_OBJECTS:annsph_eos_capi>)
target_include_directories(annsph_eos_shared INTERFACE ${_capi_includes})
target_link_libraries(annsph_eos_shared PRIVATE annsph_eos)
target_link_options(annsph_eos_shared PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/annsph_eos.map
                    -Wl,--as-needed)
# Every symbol resolved at link time, except under the sanitizers (scripts/fuzz-and-sanitize.sh):
# their runtimes come with the executable that loads the library.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  target_link_options(annsph_eos_shared PRIVATE -Wl,--no-undefined)
endif()
set_target_properties(annsph_eos_shared PROPERTIES
  OUTPUT_NAME annsph_eos EXPORT_NAME eos VERSION ${PROJECT_VERSION} SOVERSION ${ANNSPH_EOS_SOVERSION}
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/annsph_eos.map)
add_library(annsph::eos ALIAS annsph_eos_shared)

# (TARGET_OBJECTS leaves out the per-ISA kernel objects, cmake/annsph_isa.cmake: they come from its property)
add_library(annsph_eos_static STATIC
  $<TARGET_OBJECTS:annsph_eos_capi> $<TARGET_OBJECTS:annsph_eos> $<TARGET_OBJECTS:annsph_common>
  $<TARGET_PROPERTY:annsph_eos,ANNSPH_ISA_OBJECTS>)
add_dependencies(annsph_eos_static annsph_eos)
target_include_directories(annsph_eos_static INTERFACE ${_capi_includes})
set_target_properties(annsph_eos_static PROPERTIES
  OUTPUT_NAME annsph_eos EXPORT_NAME eos_static LINKER_LANGUAGE CXX
  ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/static)
add_library(annsph::eos_static ALIAS annsph_eos_static)

if(ANNSPH_BUILD_BENCH)
  add_executable(eos-capi-bench bench/eos_capi_bench.c)
  target_link_libraries(eos-capi-bench PRIVATE annsph_eos_shared)
  set_target_properties(eos-capi-bench PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
