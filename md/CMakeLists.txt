# md stage: LAMMPS through its library interface (Debian's liblammps-dev).
find_package(LAMMPS REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(OpenSSL REQUIRED)

add_library(annsph_md STATIC
  src/md_config.cpp src/lammps_input.cpp src/lammps_failure_report.cpp src/lammps_session.cpp
  src/canonical_estimators.cpp src/isotherm_run.cpp src/curve_reduction.cpp
  src/curve_smoothing.cpp src/grueneisen_data.cpp src/training_set.cpp)
target_include_directories(annsph_md PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(annsph_md PUBLIC annsph_common annsph_hdf5 LAMMPS::lammps MPI::MPI_CXX PRIVATE Eigen3::Eigen OpenSSL::Crypto)

add_executable(md-isotherms tools/md_isotherms.cpp)
target_link_libraries(md-isotherms PRIVATE annsph_md CLI11::CLI11)
