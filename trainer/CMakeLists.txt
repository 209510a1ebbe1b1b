# trainer: backpropagation with Eigen; optimisers LM (default), L-BFGS (LBFGSpp), Adam.
add_library(annsph_trainer STATIC
  src/train_config.cpp src/train_data.cpp src/isotherm_domain.cpp src/training_split.cpp src/thermo_check.cpp src/objective.cpp src/training_monitor.cpp
  src/levenberg_marquardt.cpp src/lbfgs.cpp src/adam.cpp src/train_eos.cpp)
target_include_directories(annsph_trainer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(annsph_trainer PUBLIC annsph_eos annsph_hdf5 OpenMP::OpenMP_CXX)

add_executable(eos-train tools/eos_train.cpp)
target_link_libraries(eos-train PRIVATE annsph_trainer CLI11::CLI11)

add_executable(eos-check tools/eos_check.cpp)
target_link_libraries(eos-check PRIVATE annsph_trainer CLI11::CLI11)
