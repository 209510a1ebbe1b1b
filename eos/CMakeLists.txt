# annsph_eos: the ANN EOS value type and its file format, and an analytic (linear) EOS beside it.
add_library(annsph_eos STATIC
  src/net_init.cpp src/annp_format.cpp src/sidecar.cpp src/inverse.cpp src/linear_eos.cpp src/hugoniot.cpp
  src/ann_table_eos.cpp)
target_include_directories(annsph_eos PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(annsph_eos PUBLIC annsph_common Eigen3::Eigen)
# The hot kernels (the net's forward passes, the batched EOS), once per ISA level; position
# independent, as the rest of the library (capi/CMakeLists.txt: libannsph_eos.so).
annsph_isa_kernels(annsph_eos PIC SOURCES src/ann_net.cpp src/ann_net_gradient.cpp src/ann_eos.cpp
                   INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/include
                   LINK annsph_common Eigen3::Eigen)

add_executable(eos-query tools/eos_query.cpp tools/batch_csv.cpp tools/batch_hdf5.cpp tools/table.cpp)
target_link_libraries(eos-query PRIVATE annsph_eos annsph_hdf5 CLI11::CLI11)

if(ANNSPH_BUILD_BENCH)
  add_executable(eos-bench bench/eos_bench.cpp)
  target_link_libraries(eos-bench PRIVATE annsph_eos)
endif()

# The library other codes link (C interface, Fortran module, Python module).
include(GNUInstallDirs)
add_subdirectory(capi)
include(CheckLanguage)
check_language(Fortran)
set(_have_fortran OFF)
if(CMAKE_Fortran_COMPILER)
  set(_have_fortran ON)
endif()
option(ANNSPH_FORTRAN "Build the Fortran module annsph_eos" ${_have_fortran})
if(ANNSPH_FORTRAN)
  enable_language(Fortran)
  add_subdirectory(fortran)
endif()

# The Debian interpreter: numpy and pybind11 come from apt for it (the pipelines use it too).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the annsph module and its tests")
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
option(ANNSPH_PYTHON "Build the Python module annsph" ${pybind11_FOUND})
if(ANNSPH_PYTHON)
  if(NOT ANNSPH_PYTHON_INSTALL_DIR)
    execute_process(COMMAND ${Python_EXECUTABLE} -c
      "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '', 'base': ''}).lstrip('/'))"
      OUTPUT_VARIABLE _pydir OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(ANNSPH_PYTHON_INSTALL_DIR ${_pydir} CACHE STRING "Python module's install directory, relative to the prefix")
  endif()
  add_subdirectory(python)
endif()
