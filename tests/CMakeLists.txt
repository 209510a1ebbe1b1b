# Correctness tests, one GoogleTest executable per stage. Every test here asserts physics or
# behaviour and can fail; no timing assertions (speed lives in the *-bench executables).
add_library(annsph_test_support INTERFACE)
target_include_directories(annsph_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)

add_executable(test_eos
  eos/test_ann_net.cpp eos/test_ann_net_gradient.cpp eos/test_smooth_activation.cpp eos/test_annp_format.cpp eos/test_ann_eos.cpp eos/test_inverse.cpp
  eos/test_eos_query.cpp eos/test_eos_table.cpp eos/test_eos_query_hostile.cpp eos/test_ann_table_eos.cpp)
target_link_libraries(test_eos PRIVATE annsph_eos annsph_hdf5 annsph_test_support GTest::gtest_main)
target_compile_definitions(test_eos PRIVATE EOS_QUERY_EXE="$<TARGET_FILE:eos-query>")
add_dependencies(test_eos eos-query)
gtest_discover_tests(test_eos DISCOVERY_TIMEOUT 60 PROPERTIES LABELS eos)

add_executable(test_common common/test_common.cpp common/test_hdf5_hostile.cpp common/test_aligned_allocator.cpp)
target_link_libraries(test_common PRIVATE annsph_eos annsph_hdf5 annsph_test_support GTest::gtest_main)
gtest_discover_tests(test_common DISCOVERY_TIMEOUT 60 PROPERTIES LABELS common)

foreach(stage md trainer solver pipelines consumers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()

# The kernels compiled per ISA level (cmake/annsph_isa.cmake): the same results at every level
# this CPU supports, in-process and through ANNSPH_ISA in sph-taylor and eos-query.
add_executable(test_isa isa/test_isa_levels.cpp)
target_link_libraries(test_isa PRIVATE annsph_solver annsph_test_support GTest::gtest_main)
target_compile_definitions(test_isa PRIVATE SPH_TAYLOR_EXE="$<TARGET_FILE:sph-taylor>" EOS_QUERY_EXE="$<TARGET_FILE:eos-query>"
                                            ANNSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(test_isa sph-taylor eos-query)
gtest_discover_tests(test_isa DISCOVERY_TIMEOUT 60 PROPERTIES LABELS isa)

# The C interface, linked as users link it (the shared library), against the C++ it wraps.
add_executable(test_capi capi/test_capi.cpp)
target_link_libraries(test_capi PRIVATE annsph_eos_shared annsph_eos annsph_test_support GTest::gtest_main)
gtest_discover_tests(test_capi DISCOVERY_TIMEOUT 60 PROPERTIES LABELS capi)

add_subdirectory(fuzz)
