find_package(GTest REQUIRED)
include(GoogleTest)
# Tests grouped by subject (mostly one file per source file); all in one executable to keep link time low.
add_executable(dyadsim_tests
  random_test.cpp
  params_test.cpp
  rig_test.cpp
  pid_test.cpp
  min_jerk_test.cpp
  velocity_estimator_test.cpp
  coupling_test.cpp
  probe_test.cpp
  task_test.cpp
  screen_test.cpp
  scenario_test.cpp
  scenario_errors_test.cpp
  schema_test.cpp
  protocol_test.cpp
  trial_test.cpp
  stats_test.cpp
  analysis_test.cpp
  summary_test.cpp
  report_test.cpp
  dyad_test.cpp
  human_test.cpp
  population_test.cpp
  partner_estimate_test.cpp
  robot_test.cpp
  render_test.cpp
  calibrate_test.cpp
  batch_test.cpp
  sweep_test.cpp
  regress_test.cpp
  data_doc_test.cpp
)
target_include_directories(dyadsim_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(dyadsim_tests PRIVATE DYADSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(dyadsim_tests PRIVATE dyadsim_experiment dyadsim_render GTest::gtest_main GTest::gmock)
gtest_discover_tests(dyadsim_tests DISCOVERY_TIMEOUT 60)

# The command line's batch paths, end to end (tests/cli/batch_paths.sh).
set(batch_modes jobs shards resume sweep regress)
if(DYADSIM_MPI)
  find_program(MPIRUN mpirun REQUIRED)
  list(APPEND batch_modes mpi)
endif()
foreach(mode IN LISTS batch_modes)
  add_test(NAME cli.batch.${mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/batch_paths.sh ${mode} $<TARGET_FILE:dyadsim>
                   ${PROJECT_SOURCE_DIR}/scenarios/smoke.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli-${mode})
endforeach()

# Bad command-line input: exit codes, messages naming key and value, no files (tests/cli/errors.sh).
add_test(NAME cli.errors
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/errors.sh $<TARGET_FILE:dyadsim>
                 ${PROJECT_SOURCE_DIR}/scenarios/smoke.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli-errors)
# docs/scenario.md is generated from the parameter declarations: fails when it is stale
# (regenerate: dyadsim scenario --markdown > docs/scenario.md).
add_test(NAME docs.scenario
         COMMAND sh -c "\"$1\" scenario --markdown | diff -u \"$2\" -" sh $<TARGET_FILE:dyadsim>
                 ${PROJECT_SOURCE_DIR}/docs/scenario.md)
# Any analysed trial regenerated from its reproduce or batch folder (tests/cli/regenerate.py).
if(NOT Python_EXECUTABLE)  # Debian's python3 (CMakeLists.txt), where the h5py of scripts/install-deps is
  find_program(Python_EXECUTABLE python3 REQUIRED)
endif()
add_test(NAME cli.regenerate
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/regenerate.py $<TARGET_FILE:dyadsim>
                 ${PROJECT_SOURCE_DIR}/scenarios/smoke.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli-regenerate)
# samples.h5 against samples.csv, column by column (tests/cli/samples_h5.py, h5py).
add_test(NAME cli.samples_h5
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/samples_h5.py $<TARGET_FILE:dyadsim>
                 ${PROJECT_SOURCE_DIR}/scenarios/smoke.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli-samples-h5)
set_tests_properties(cli.samples_h5 PROPERTIES SKIP_RETURN_CODE 77)  # no h5py
# Faults: kills at every write phase, a full disk, corrupted resume and merge, two batches
# at once (tests/cli/faults.sh; exit 77: skipped, e.g. no permission to mount a tmpfs).
foreach(mode IN ITEMS trial reproduce render batch resume merge lock disk)
  add_test(NAME cli.faults.${mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/faults.sh ${mode} $<TARGET_FILE:dyadsim>
                   ${PROJECT_SOURCE_DIR}/scenarios/smoke.yaml ${CMAKE_CURRENT_BINARY_DIR}/faults-${mode})
  set_tests_properties(cli.faults.${mode} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
# index.html as a browser reads it: every table, figure, caption and link (tests/cli/report_page.py).
add_test(NAME cli.report_page
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_page.py $<TARGET_FILE:dyadsim>
                 ${PROJECT_SOURCE_DIR}/scenarios/smoke.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli-report-page)
# index.html in a real browser: headless Chromium loads it, every table of report.md and
# every image there (tests/cli/report_browser.py; exit 77: skipped, no chromium).
add_test(NAME cli.report_browser
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_browser.py $<TARGET_FILE:dyadsim>
                 ${PROJECT_SOURCE_DIR}/scenarios/smoke.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli-report-browser)
set_tests_properties(cli.report_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)  # a browser that hangs fails
# --progress: lines on stderr, the same output folder and stdout (tests/cli/progress.sh).
foreach(mode IN ITEMS reproduce sweep calibrate)
  add_test(NAME cli.progress.${mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/progress.sh ${mode} $<TARGET_FILE:dyadsim>
                   ${PROJECT_SOURCE_DIR}/scenarios/smoke.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli-progress-${mode})
endforeach()

# The Python module (tests/python/, pytest): against the command line's own files.
if(DYADSIM_WITH_PYTHON)
  foreach(file IN ITEMS scenario trial reproduce partner)
    add_test(NAME python.${file}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${file}.py)
    set_tests_properties(python.${file} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;DYADSIM_CLI=$<TARGET_FILE:dyadsim>;DYADSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
  # The example runs (on the smoke scenario, to be short).
  add_test(NAME python.example
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/examples/partner_demo.py
                   --scenario ${PROJECT_SOURCE_DIR}/scenarios/smoke.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/python-demo)
  set_tests_properties(python.example PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
endif()

# The folders include one way (tests/cli/layers.sh): the order the library targets link in.
add_test(NAME layers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/layers.sh ${PROJECT_SOURCE_DIR})
