# One fuzz target per parser. Always built: a replay executable per target that runs the kept
# corpus (tests/fuzz/corpus/NAME/: seeds and every input that once failed) as a normal test.
# With ANNSPH_FUZZ=ON (clang, the project built with -fsanitize=fuzzer-no-link,address,undefined;
# scripts/test.sh does this in build-asan/) also the libFuzzer executables fuzz_NAME.
option(ANNSPH_FUZZ "Build libFuzzer targets (needs clang and sanitizer flags)" OFF)

function(annsph_fuzz name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  foreach(kind replay fuzz)
    if(kind STREQUAL "fuzz" AND NOT ANNSPH_FUZZ)
      continue()
    endif()
    set(exe fuzz_${name})
    set(extra)
    if(kind STREQUAL "replay")
      set(exe fuzz_replay_${name})
      set(extra replay_main.cpp)
    endif()
    add_executable(${exe} fuzz_${name}.cpp fuzz_entry.cpp ${extra} ${F_SOURCES})
    target_link_libraries(${exe} PRIVATE ${F_LIBS} annsph_test_support)
    target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/eos/tools)
    if(kind STREQUAL "fuzz")
      target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    endif()
  endforeach()
  add_test(NAME fuzz_corpus_${name} COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz_corpus_${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

annsph_fuzz(annp LIBS annsph_eos)
annsph_fuzz(sidecar LIBS annsph_eos)
annsph_fuzz(batch_csv SOURCES ${CMAKE_SOURCE_DIR}/eos/tools/batch_csv.cpp LIBS annsph_eos)
annsph_fuzz(batch_hdf5 SOURCES ${CMAKE_SOURCE_DIR}/eos/tools/batch_hdf5.cpp ${CMAKE_SOURCE_DIR}/eos/tools/batch_csv.cpp
            LIBS annsph_eos annsph_hdf5)
annsph_fuzz(scene LIBS annsph_solver)
annsph_fuzz(checkpoint LIBS annsph_solver)
annsph_fuzz(md_config LIBS annsph_md)
annsph_fuzz(train_config LIBS annsph_trainer)
