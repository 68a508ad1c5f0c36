# The pass/fail suite (ctest). Benchmarks live in tests/benchmarks and are not part of it.
if(SILO_BUILD_ANALYSIS)
  add_subdirectory(unit/analysis)
  add_subdirectory(fuzz)
endif()
if(SILO_BUILD_PLUGIN)
  add_subdirectory(unit/plugin)
  add_subdirectory(lammps)
endif()

# The reproduction report: regenerates from the committed results; collect.sh merges new runs.
if(SILO_BUILD_ANALYSIS)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME docs.test_reproduction
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/docs/test_reproduction.py)
  set_tests_properties(docs.test_reproduction PROPERTIES TIMEOUT 300
    ENVIRONMENT "SILO_CSD=$<TARGET_FILE:csd_cli>")
  add_test(NAME docs.test_avalanches_report
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/docs/test_avalanches_report.py)
  set_tests_properties(docs.test_avalanches_report PROPERTIES TIMEOUT 120
    ENVIRONMENT "SILO_CSD=$<TARGET_FILE:csd_cli>")
  add_test(NAME docs.test_performance_report
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/docs/test_performance_report.py)
  set_tests_properties(docs.test_performance_report PROPERTIES TIMEOUT 60
    ENVIRONMENT "SILO_CSD=$<TARGET_FILE:csd_cli>")
  add_test(NAME docs.test_beyond_report
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/docs/test_beyond_report.py)
  set_tests_properties(docs.test_beyond_report PROPERTIES TIMEOUT 120
    ENVIRONMENT "SILO_CSD=$<TARGET_FILE:csd_cli>")
  add_test(NAME docs.test_stability_report
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/docs/test_stability_report.py)
  set_tests_properties(docs.test_stability_report PROPERTIES TIMEOUT 120
    ENVIRONMENT "SILO_CSD=$<TARGET_FILE:csd_cli>")
endif()

# The scene and sweep-runner tests (python3 standard library; each prints what it checks).
if(SILO_BUILD_PLUGIN)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  foreach(t test_shape_table test_scene_shapes test_scene_sizes test_scene_outputs
            test_scene_avalanches test_sweep_resume test_sweep_partitions test_sweep_analysis
            test_sweep_sizes test_resume_ranks test_slurm)
    add_test(NAME inputs.${t} COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/inputs/tests/${t}.py)
    set_tests_properties(inputs.${t} PROPERTIES TIMEOUT 900
      ENVIRONMENT "SILO_LMP=$<TARGET_FILE:lmp_silo>;SILO_CSD=$<TARGET_FILE:csd_cli>;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_plm_rsh_agent=/bin/false")
  endforeach()
  # a one-node Slurm cluster started by the test (ctest -L slurm); 77: Slurm or munge cannot run
  set_tests_properties(inputs.test_slurm PROPERTIES LABELS slurm SKIP_RETURN_CODE 77)
endif()
