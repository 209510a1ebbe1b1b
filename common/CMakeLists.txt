# annsph_common: what every stage shares that is not the EOS (errors, validated JSON,
# atomic writes, HDF5, provenance). md, trainer, eos and solver all depend on it; it depends on
# none of them.
find_package(OpenSSL REQUIRED)

add_library(annsph_common STATIC
  src/error.cpp src/atomic_file.cpp src/temp_cleanup.cpp src/json_reader.cpp src/provenance.cpp src/hdf5_io.cpp)
target_include_directories(annsph_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${HDF5_INCLUDE_DIRS})
target_link_libraries(annsph_common PUBLIC annsph_flags nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES}
                      PRIVATE OpenSSL::Crypto)
target_include_directories(annsph_common PRIVATE ${CMAKE_BINARY_DIR}/generated)
add_dependencies(annsph_common annsph_git_commit)
