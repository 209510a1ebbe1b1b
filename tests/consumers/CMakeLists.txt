# Out-of-tree consumers of an installed annsph: the tree is installed into a temporary prefix,
# eos-query's answers are recorded, then a C, a C++ and a Fortran project are configured and
# built against the prefix by CTest (--build-and-test) and a Python script imports the installed
# module; each must give eos-query's P, T, K (1e-12 relative) and its FILE:LINE messages.
set(_prefix ${CMAKE_BINARY_DIR}/consumers/prefix)
set(_ref ${CMAKE_BINARY_DIR}/consumers/reference)
set(_eos ${CMAKE_SOURCE_DIR}/pipelines/eos/Cu.EOS.ANNp)
set(_malformed ${CMAKE_CURRENT_SOURCE_DIR}/data/malformed.ANNp)
set(_examples ${CMAKE_CURRENT_SOURCE_DIR}/examples)
set(_args ${_eos} ${_ref}/reference.csv ${_malformed} ${_ref}/expected_error.txt)

add_test(NAME consumers_install
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${_prefix} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_tree.cmake)
set_tests_properties(consumers_install PROPERTIES FIXTURES_SETUP annsph_installed LABELS consumers)
add_test(NAME consumers_reference
         COMMAND ${CMAKE_COMMAND} -DQUERY=$<TARGET_FILE:eos-query> -DEOS=${_eos}
                 -DSTATES=${CMAKE_CURRENT_SOURCE_DIR}/data/states.csv -DMALFORMED=${_malformed} -DOUT=${_ref}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/make_reference.cmake)
set_tests_properties(consumers_reference PROPERTIES FIXTURES_SETUP annsph_reference LABELS consumers)

set(_langs c cxx)
if(TARGET annsph_eos_fortran)
  list(APPEND _langs fortran)
endif()
foreach(lang ${_langs})
  add_test(NAME consumer_${lang}
           COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/${lang}
                   ${CMAKE_BINARY_DIR}/consumers/${lang} --build-generator ${CMAKE_GENERATOR} --build-noclean
                   --build-options -DCMAKE_PREFIX_PATH=${_prefix} -DCMAKE_BUILD_TYPE=Release
                   -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -DCMAKE_Fortran_COMPILER=${CMAKE_Fortran_COMPILER}
                   -DEOS=${_eos} -DREFERENCE=${_ref}/reference.csv -DMALFORMED=${_malformed}
                   -DEXPECTED_ERROR=${_ref}/expected_error.txt -DEXAMPLES=${_examples}
                   --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)
  set_tests_properties(consumer_${lang} PROPERTIES FIXTURES_REQUIRED "annsph_installed;annsph_reference"
                       LABELS consumers TIMEOUT 300)
endforeach()

add_test(NAME consumer_pkgconfig
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${_prefix} -DCC=${CMAKE_C_COMPILER} -DEXAMPLE=${_examples}/example.c
                 -DEOS=${_eos} -DOUT=${CMAKE_BINARY_DIR}/consumers/example_pkgconfig
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/pkgconfig_consumer.cmake)
set_tests_properties(consumer_pkgconfig PROPERTIES FIXTURES_REQUIRED annsph_installed LABELS consumers)

if(TARGET annsph_python)
  set(_pypath ${_prefix}/${ANNSPH_PYTHON_INSTALL_DIR})
  add_test(NAME consumer_python
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${_pypath}
                   ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/consumer.py ${_args} ${_prefix})
  add_test(NAME example_python
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${_pypath} ${Python_EXECUTABLE} ${_examples}/example.py ${_eos})
  set_tests_properties(consumer_python example_python PROPERTIES
                       FIXTURES_REQUIRED "annsph_installed;annsph_reference" LABELS consumers)
endif()

add_test(NAME readme_examples_verbatim
         COMMAND ${CMAKE_COMMAND} -DREADME=${CMAKE_SOURCE_DIR}/README.md -DEXAMPLES=${_examples}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme.cmake)
set_tests_properties(readme_examples_verbatim PROPERTIES LABELS consumers)
