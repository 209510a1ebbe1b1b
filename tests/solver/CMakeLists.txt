find_package(MPI REQUIRED COMPONENTS CXX)
add_executable(test_solver test_exact_sum.cpp test_kernel_and_sums.cpp test_materials.cpp test_dislocation.cpp test_simulation.cpp
  test_scene_keys.cpp test_measure.cpp test_sph_taylor_hostile.cpp test_restart.cpp test_anvil.cpp test_bulk_viscosity.cpp test_face_check.cpp
  test_total_lagrangian.cpp)
target_link_libraries(test_solver PRIVATE annsph_solver annsph_test_support GTest::gtest_main)
target_compile_definitions(test_solver PRIVATE SPH_TAYLOR_EXE="$<TARGET_FILE:sph-taylor>"
                                               MPIEXEC_EXE="${MPIEXEC_EXECUTABLE}" ANNSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(test_solver sph-taylor)
gtest_discover_tests(test_solver DISCOVERY_TIMEOUT 60 PROPERTIES LABELS solver)

# The slab decomposition against one rank, in-process, on 1 to 4 ranks (more than 2 on 2 cores: oversubscribed).
add_executable(test_solver_mpi test_solver_mpi.cpp)
target_link_libraries(test_solver_mpi PRIVATE annsph_solver annsph_test_support GTest::gtest MPI::MPI_CXX)
target_compile_definitions(test_solver_mpi PRIVATE ANNSPH_SHIPPED_EOS="${CMAKE_SOURCE_DIR}/pipelines/eos/Cu.EOS.ANNp")
foreach(ranks 1 2 3 4)
  add_test(NAME solver_decomposition_${ranks}_ranks
    COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=1
            ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks}
            $<TARGET_FILE:test_solver_mpi>)
  set_tests_properties(solver_decomposition_${ranks}_ranks PROPERTIES TIMEOUT 600 LABELS solver RUN_SERIAL TRUE)
endforeach()
# and with two threads per rank: the same trajectory and energies
add_test(NAME solver_decomposition_2_ranks_2_threads
  COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=2
          ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2
          $<TARGET_FILE:test_solver_mpi> --gtest_filter=Decomposition.SameTrajectory*:Decomposition.Handing*)
set_tests_properties(solver_decomposition_2_ranks_2_threads PROPERTIES TIMEOUT 600 LABELS solver RUN_SERIAL TRUE)

# ParaView opens the XDMF index of the HDF5 snapshots and reads back the solver's numbers. Needs
# pvpython (Debian's python3-paraview, not in scripts/install-deps.sh by default: see there).
find_program(ANNSPH_PVPYTHON pvpython)
if(ANNSPH_PVPYTHON)
  add_test(NAME solver_snapshots_in_paraview
    COMMAND ${CMAKE_COMMAND} -DSPH=$<TARGET_FILE:sph-taylor> -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DPVPYTHON=${ANNSPH_PVPYTHON}
            -DDIR=${CMAKE_CURRENT_BINARY_DIR}/paraview_check -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/paraview
            -P ${CMAKE_CURRENT_SOURCE_DIR}/paraview/check_snapshots.cmake)
  set_tests_properties(solver_snapshots_in_paraview PROPERTIES TIMEOUT 300 LABELS solver)
else()
  message(STATUS "pvpython not found: the ParaView snapshot test is skipped (apt-get install python3-paraview)")
  add_test(NAME solver_snapshots_in_paraview
    COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: pvpython not found (Debian package python3-paraview); the XDMF/HDF5 snapshots were not checked in ParaView")
  set_tests_properties(solver_snapshots_in_paraview PROPERTIES LABELS solver SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()
