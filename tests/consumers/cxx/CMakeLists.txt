# An out-of-tree C++ project using an installed annsph through annsph/eos.hpp.
cmake_minimum_required(VERSION 3.25)
project(annsph_consumer_cxx LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(annsph 0.1 REQUIRED)
add_executable(consumer_cxx consumer.cpp)
target_link_libraries(consumer_cxx PRIVATE annsph::eos)
enable_testing()
add_test(NAME consumer_cxx COMMAND consumer_cxx ${EOS} ${REFERENCE} ${MALFORMED} ${EXPECTED_ERROR})
