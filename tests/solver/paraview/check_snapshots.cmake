# CTest: a small shot on 2 ranks writes HDF5 + XDMF and extended XYZ snapshots; pvpython then opens
# the XDMF index and compares it with the XYZ (check_snapshots.py).
# -D SPH=sph-taylor -D MPIEXEC=mpiexec -D PVPYTHON=pvpython -D DIR=work folder -D SRC=this folder
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
file(WRITE ${DIR}/scene.json [=[
{"rod": {"length_m": 0.004, "diameter_m": 0.003}, "particles": {"spacing_m": 5e-4},
 "impact_velocity_m_s": 200, "material": {"model": "dislocation"},
 "eos": {"type": "linear", "rho0_kg_m3": 8930, "K0_Pa": 140e9, "cv_J_kgK": 385},
 "time": {"integrator": "leapfrog", "cfl": 0.3, "end_time_s": 1e-6},
 "output": {"snapshot_every_s": 3e-7, "checkpoint_every_s": 0, "progress_every_s": 1e6,
            "snapshot_formats": ["hdf5", "xyz"],
            "snapshot_fields": ["velocity", "von_mises", "plastic_strain", "temperature", "density", "pressure"]}}
]=])
execute_process(COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=1
                        ${MPIEXEC} --allow-run-as-root --oversubscribe -np 2 ${SPH} --scene ${DIR}/scene.json --out ${DIR}/out
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sph-taylor failed (${rc}):\n${out}")
endif()
execute_process(COMMAND ${PVPYTHON} --force-offscreen-rendering ${SRC}/check_snapshots.py ${DIR}/out
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ParaView's reading of the snapshots disagrees with the solver's (${rc})")
endif()
