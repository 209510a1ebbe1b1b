# The whole chain on the quick preset, as CI's end-to-end test (a few minutes on 2 cores).
find_program(MAKE_EXE make REQUIRED)
add_test(NAME pipeline_quick_end_to_end
  COMMAND ${CMAKE_COMMAND} -E env MPIRUN=mpirun\ --allow-run-as-root\ -np\ 2
          ${MAKE_EXE} -j2 -C ${CMAKE_SOURCE_DIR}/pipelines PRESET=quick RUN=${CMAKE_BINARY_DIR}/pipeline-quick
          BIN=${CMAKE_BINARY_DIR}/bin all)
set_tests_properties(pipeline_quick_end_to_end PROPERTIES TIMEOUT 1800 LABELS pipelines RUN_SERIAL TRUE)
add_test(NAME pipeline_quick_report_is_complete
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py ${CMAKE_BINARY_DIR}/pipeline-quick)
set_tests_properties(pipeline_quick_report_is_complete PROPERTIES DEPENDS pipeline_quick_end_to_end LABELS pipelines
                     FIXTURES_REQUIRED pipeline_quick)
set_tests_properties(pipeline_quick_end_to_end PROPERTIES FIXTURES_SETUP pipeline_quick)

# A velocity cell that is not a plain number must stop Make before any recipe (shell word) sees it.
add_test(NAME pipelines_refuse_hostile_shot_names
  COMMAND make -n -C ${CMAKE_SOURCE_DIR}/pipelines PRESET=quick TABLE=${CMAKE_CURRENT_SOURCE_DIR}/data/hostile_table_a1.csv all)
set_tests_properties(pipelines_refuse_hostile_shot_names PROPERTIES LABELS pipelines
  PASS_REGULAR_EXPRESSION "column velocity_m_s: expected plain decimal numbers")

# md-cost: its reductions against exact cases, and the target's recipe (dry run).
add_test(NAME pipelines_md_cost_reductions COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_md_cost.py)
set_tests_properties(pipelines_md_cost_reductions PROPERTIES LABELS pipelines)
add_test(NAME pipelines_md_cost_target
  COMMAND make -n -C ${CMAKE_SOURCE_DIR}/pipelines RUN=${CMAKE_BINARY_DIR}/md-cost-dry BIN=${CMAKE_BINARY_DIR}/bin md-cost)
set_tests_properties(pipelines_md_cost_target PROPERTIES LABELS pipelines PASS_REGULAR_EXPRESSION "md_cost.py run --config")

# reproduce: the table's errors and the article-minus-centre summary against a hand-made table.
add_test(NAME pipelines_reproduce_table COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_reproduce.py)
set_tests_properties(pipelines_reproduce_table PROPERTIES LABELS pipelines)

# A pipeline script given a file that does not exist names it in one line (no traceback).
add_test(NAME pipelines_scripts_name_a_missing_file
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/pipelines/scripts/make_scenes.py --table ${CMAKE_BINARY_DIR}/no-such-table.csv
          --template ${CMAKE_SOURCE_DIR}/solver/scenes/taylor_92.6_fast.json --eos no.ANNp --out ${CMAKE_BINARY_DIR}/no-scenes --spacing 4e-4)
set_tests_properties(pipelines_scripts_name_a_missing_file PROPERTIES LABELS pipelines
  PASS_REGULAR_EXPRESSION "make_scenes.py: .*no-such-table.csv: No such file or directory" FAIL_REGULAR_EXPRESSION "Traceback")

# calibrate.py --include: an earlier sweep's rows join the choice; another spacing or estimator is refused.
add_test(NAME pipelines_calibrate_include COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_calibrate_include.py)
set_tests_properties(pipelines_calibrate_include PROPERTIES LABELS pipelines)

# power_law_floor.py: the calibration's baseline of power laws fitted to the experiments.
add_test(NAME pipelines_power_law_floor COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_power_law_floor.py)
set_tests_properties(pipelines_power_law_floor PROPERTIES LABELS pipelines)

# verify.py --import-csv: an earlier verify.csv's spacings join the convergence table without being run again.
add_test(NAME pipelines_verify_import COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_verify_import.py)
set_tests_properties(pipelines_verify_import PROPERTIES LABELS pipelines)
# verify_face.py: a variant that stops on its own diagnostic is reported with its step; other failures fail it.
add_test(NAME pipelines_verify_face COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_verify_face.py)
set_tests_properties(pipelines_verify_face PROPERTIES LABELS pipelines)

# SHOT_SEEDS: one scene and run per shot and seed; the table's mean and half range over the seeds.
add_test(NAME pipelines_shot_seeds COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_collect_shots_seeds.py)
set_tests_properties(pipelines_shot_seeds PROPERTIES LABELS pipelines)
add_test(NAME pipelines_shot_seeds_target
  COMMAND make -n -C ${CMAKE_SOURCE_DIR}/pipelines RUN=${CMAKE_BINARY_DIR}/shot-seeds-dry BIN=${CMAKE_BINARY_DIR}/bin SHOT_SEEDS=1,2 shots)
set_tests_properties(pipelines_shot_seeds_target PROPERTIES LABELS pipelines
  PASS_REGULAR_EXPRESSION "scenes/v92[.]6_seed2[.]json --out [^ ]*/shots/v92[.]6_seed2.*collect_shots[.]py .*--seeds 1,2")
add_test(NAME pipelines_shot_seeds_refused
  COMMAND make -n -C ${CMAKE_SOURCE_DIR}/pipelines RUN=${CMAKE_BINARY_DIR}/shot-seeds-dry BIN=${CMAKE_BINARY_DIR}/bin SHOT_SEEDS=1,x shots)
set_tests_properties(pipelines_shot_seeds_refused PROPERTIES LABELS pipelines
  PASS_REGULAR_EXPRESSION "SHOT_SEEDS=1,x: expected distinct comma-separated positive integers")
add_test(NAME pipelines_shot_seeds_repeated_refused
  COMMAND make -n -C ${CMAKE_SOURCE_DIR}/pipelines RUN=${CMAKE_BINARY_DIR}/shot-seeds-dry BIN=${CMAKE_BINARY_DIR}/bin SHOT_SEEDS=1,2,1 shots)
set_tests_properties(pipelines_shot_seeds_repeated_refused PROPERTIES LABELS pipelines
  PASS_REGULAR_EXPRESSION "SHOT_SEEDS=1,2,1: expected distinct comma-separated positive integers")

# sweep.py: done whatever the output keys; a stopped run continues from its own checkpoint, not another scene's.
add_test(NAME pipelines_sweep_resume COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_resume.py)
set_tests_properties(pipelines_sweep_resume PROPERTIES LABELS pipelines)
