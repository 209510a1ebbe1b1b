add_executable(test_trainer test_objective.cpp test_eos_train.cpp test_eos_train_hostile.cpp test_thermo_check.cpp)
target_link_libraries(test_trainer PRIVATE annsph_trainer annsph_test_support GTest::gtest_main)
target_compile_definitions(test_trainer PRIVATE EOS_TRAIN_EXE="$<TARGET_FILE:eos-train>" EOS_QUERY_EXE="$<TARGET_FILE:eos-query>"
  EOS_CHECK_EXE="$<TARGET_FILE:eos-check>")
add_dependencies(test_trainer eos-train eos-query eos-check)
gtest_discover_tests(test_trainer DISCOVERY_TIMEOUT 60 PROPERTIES LABELS trainer)
