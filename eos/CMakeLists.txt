# annsph_eos: the ANN EOS value type and its file format.
add_library(annsph_eos STATIC
  src/ann_net.cpp src/ann_net_gradient.cpp src/net_init.cpp src/annp_format.cpp src/sidecar.cpp src/ann_eos.cpp src/inverse.cpp src/hugoniot.cpp)
target_include_directories(annsph_eos PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(annsph_eos PUBLIC annsph_common Eigen3::Eigen)

add_executable(eos-query tools/eos_query.cpp tools/batch_csv.cpp tools/batch_hdf5.cpp)
target_link_libraries(eos-query PRIVATE annsph_eos CLI11::CLI11)

if(ANNSPH_BUILD_BENCH)
  add_executable(eos-bench bench/eos_bench.cpp)
  target_link_libraries(eos-bench PRIVATE annsph_eos)
endif()
