# annsph_common: what every stage shares that is not the EOS (errors, validated JSON,
# atomic writes, provenance). md, trainer, eos and solver all depend on it; it depends on
# none of them.
find_package(OpenSSL REQUIRED)

add_library(annsph_common STATIC
  src/error.cpp src/isa.cpp src/atomic_file.cpp src/temp_cleanup.cpp src/json_reader.cpp src/provenance.cpp)
target_include_directories(annsph_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(annsph_common PUBLIC annsph_flags nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto)
target_include_directories(annsph_common PRIVATE ${CMAKE_BINARY_DIR}/generated)
add_dependencies(annsph_common annsph_git_commit)
if(ANNSPH_ISA_DISPATCH)
  target_compile_definitions(annsph_common PRIVATE ANNSPH_ISA_DISPATCH)
endif()

# The HDF5 layer (annsph/common/hdf5_io.hpp), built twice: against the serial HDF5 for md, the
# trainer and eos-query, and against the Open MPI HDF5 for the solver, whose ranks write one file
# together. The two libraries export the same symbols, so one executable links exactly one
# flavour (CMake refuses a target that would get both); the EOS library links neither.
add_library(annsph_hdf5 STATIC src/hdf5_io.cpp src/hdf5_checks.cpp)
target_include_directories(annsph_hdf5 SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(annsph_hdf5 PUBLIC annsph_common ${HDF5_C_LIBRARIES})

add_library(annsph_hdf5_mpi STATIC src/hdf5_io.cpp src/hdf5_checks.cpp)
target_link_libraries(annsph_hdf5_mpi PUBLIC annsph_common PkgConfig::HDF5_OPENMPI MPI::MPI_C)

set_target_properties(annsph_hdf5 PROPERTIES INTERFACE_ANNSPH_HDF5_FLAVOUR serial)
set_target_properties(annsph_hdf5_mpi PROPERTIES INTERFACE_ANNSPH_HDF5_FLAVOUR openmpi)
set_property(TARGET annsph_hdf5 annsph_hdf5_mpi APPEND PROPERTY COMPATIBLE_INTERFACE_STRING ANNSPH_HDF5_FLAVOUR)
