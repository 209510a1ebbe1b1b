# solver: SPH Taylor impact. sph/ (kernel, neighbours, sums, rod), material/ (EOS adapters,
# elastic, j2, dislocation/), simd/ (the one SIMD layer of the pair sums and the material kernels),
# parallel/ (MPI slabs and halos), scene/ (JSON), run/ (the step: integrators/, the run state),
# io/ (file formats), shot/ (the loop of a shot and its outputs), measure/ (the deformed rod's
# diameters and profile).
find_package(MPI REQUIRED COMPONENTS CXX)
add_library(annsph_solver STATIC
  measure/footprint.cpp measure/face_check.cpp measure/shot_shape.cpp
  sph/particles.cpp sph/total_lagrangian.cpp sph/bulk_viscosity.cpp sph/viscosity_reconstruction.cpp sph/memory_estimate.cpp sph/kernel_normalisation.cpp sph/rod_geometry.cpp
  material/material.cpp material/elastic_vtable.cpp material/j2_vtable.cpp material/j2_config.cpp material/material_config.cpp
  material/dislocation/slip_systems.cpp material/dislocation/dislocation_config.cpp material/dislocation/dislocation_material_vtable.cpp
  material/eos/solver_eos.cpp material/eos/eos_config.cpp
  parallel/partition.cpp parallel/exact_sum.cpp parallel/comm.cpp parallel/halo.cpp parallel/migrate.cpp run/simulation_parallel.cpp
  scene/scene.cpp scene/scene_identity.cpp run/simulation.cpp
  run/integrators/integrator.cpp run/integrators/euler.cpp run/integrators/symplectic.cpp run/integrators/leapfrog.cpp run/integrators/leapfrog_total_lagrangian.cpp
  io/snapshot_fields.cpp io/snapshot_xyz.cpp io/particle_h5.cpp io/snapshot_h5.cpp io/checkpoint.cpp
  shot/timeseries.cpp shot/output_schedule.cpp shot/summary.cpp shot/profile_csv.cpp shot/restart.cpp shot/shot_runner.cpp)
# The pair sums are explicit SIMD (simd/simd.hpp, in sph/rates.cpp); these flags let GCC keep
# sqrt inline (no errno) and fuse the scalar tails. The order of every sum is still fixed at compile
# time, so results stay deterministic and independent of the thread and rank count.
set_source_files_properties(sph/rates.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-fassociative-math;-fno-signed-zeros;-fno-trapping-math")
target_include_directories(annsph_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(annsph_solver PUBLIC annsph_eos annsph_hdf5_mpi OpenMP::OpenMP_CXX MPI::MPI_CXX)
# The hot kernels (neighbour search, pair sums, the material models' particle loops), once per
# ISA level (cmake/annsph_isa.cmake).
annsph_isa_kernels(annsph_solver
  SOURCES sph/neighbour_list.cpp sph/rates.cpp material/elastic.cpp material/j2.cpp
          material/dislocation/dislocation_model.cpp material/dislocation/dislocation_material.cpp
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR} LINK annsph_eos annsph_hdf5_mpi OpenMP::OpenMP_CXX MPI::MPI_CXX)

add_executable(sph-taylor tools/sph_taylor.cpp)
target_link_libraries(sph-taylor PRIVATE annsph_solver CLI11::CLI11)

if(ANNSPH_BUILD_BENCH)
  add_executable(sph-bench bench/sph_bench.cpp)
  target_link_libraries(sph-bench PRIVATE annsph_solver)
  add_executable(sph-memory bench/memory_bench.cpp)
  target_link_libraries(sph-memory PRIVATE annsph_solver)
  add_executable(sph-snapshot-bench bench/snapshot_bench.cpp)
  target_link_libraries(sph-snapshot-bench PRIVATE annsph_solver)
  add_executable(sph-weak bench/weak_scaling.cpp)
  target_link_libraries(sph-weak PRIVATE annsph_solver)
  add_executable(sph-exact-sum-bench bench/exact_sum_bench.cpp)
  target_link_libraries(sph-exact-sum-bench PRIVATE annsph_solver)
endif()
