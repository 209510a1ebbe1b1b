add_executable(test_md test_main_mpi.cpp test_md_config.cpp test_curve_reduction.cpp test_curve_smoothing.cpp
               test_grueneisen_data.cpp test_canonical_estimators.cpp test_force_field.cpp test_md_isotherms_cli.cpp
               test_md_hostile_input.cpp)
target_link_libraries(test_md PRIVATE annsph_md annsph_eos annsph_test_support GTest::gtest)
target_compile_definitions(test_md PRIVATE MD_ISOTHERMS_EXE="$<TARGET_FILE:md-isotherms>"
                           MD_PRESETS_DIR="${CMAKE_SOURCE_DIR}/md/presets")
add_dependencies(test_md md-isotherms)
gtest_discover_tests(test_md DISCOVERY_TIMEOUT 60 PROPERTIES LABELS md)
