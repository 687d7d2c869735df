find_package(Catch2 2.13 REQUIRED)
include(Catch)

# Catch2's main and the shared test helpers (reference-vector reader, comparisons), built once.
add_library(pilco_test_support STATIC support/catch_main.cpp support/reference.cpp)
target_include_directories(pilco_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pilco_test_support PUBLIC Catch2::Catch2 pilco_core yaml-cpp PRIVATE pilco_options)
# Catch2 and Eigen dominate the compile time of every test file: precompile them once.
set_source_files_properties(support/catch_main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
target_precompile_headers(pilco_test_support PRIVATE <catch2/catch.hpp> <Eigen/Dense> <yaml-cpp/yaml.h> <vector> <string>)
target_compile_definitions(pilco_test_support PUBLIC
  PILCO_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/reference")

# One test program per library module: tests/unit/<module>/*.cpp.
function(pilco_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${module}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${module} ${sources})
  target_include_directories(test_${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
  target_precompile_headers(test_${module} REUSE_FROM pilco_test_support)
  target_link_libraries(test_${module} PRIVATE pilco_test_support ${ARGN} pilco_options)
  catch_discover_tests(test_${module} TEST_PREFIX "${module}: " PROPERTIES LABELS "${module}")
endfunction()

pilco_module_tests(core pilco_core)
pilco_module_tests(moments pilco_moments)
pilco_module_tests(gp pilco_gp)
pilco_module_tests(policy pilco_policy)
pilco_module_tests(cost pilco_cost)
pilco_module_tests(propagation pilco_propagation)
pilco_module_tests(plant pilco_plant)
pilco_module_tests(io pilco_io pilco_scenario)
pilco_module_tests(opt pilco_opt)
pilco_module_tests(scenario pilco_scenario)
pilco_module_tests(train pilco_train)
pilco_module_tests(learn pilco_learn)
pilco_module_tests(report pilco_report)
pilco_module_tests(sweep pilco_sweep)
pilco_module_tests(contract pilco_lib)

# ------------------------------------------------------------------------------------------------
# The tests' Python: one that imports jsonschema and yaml. .ci/install-deps puts them into
# Debian's python3 (python3-jsonschema, python3-yaml); a python3 found earlier on PATH (pyenv, a
# virtual environment) is taken only when it has them too. The shell tests find it first on PATH.
# ------------------------------------------------------------------------------------------------
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(PILCO_TEST_PYTHON "")
foreach(candidate ${Python3_EXECUTABLE} /usr/bin/python3)
  execute_process(COMMAND ${candidate} -c "import jsonschema, yaml" RESULT_VARIABLE status
                  OUTPUT_QUIET ERROR_QUIET)
  if(status EQUAL 0)
    set(PILCO_TEST_PYTHON ${candidate})
    break()
  endif()
endforeach()
if(NOT PILCO_TEST_PYTHON)
  message(WARNING "No python3 imports jsonschema and yaml (run .ci/install-deps): the schema, cli "
                  "and harness tests will fail")
  set(PILCO_TEST_PYTHON ${Python3_EXECUTABLE})
endif()
get_filename_component(pilco_test_python_dir ${PILCO_TEST_PYTHON} DIRECTORY)
set(PILCO_TEST_PATH "PATH=path_list_prepend:${pilco_test_python_dir}")

# ------------------------------------------------------------------------------------------------
# Command-line tests of the pilco program (tests/cli): exit codes and messages. Label: cli.
# ------------------------------------------------------------------------------------------------
set(PILCO_CLI_TEST_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh)
function(pilco_cli_test title)
  add_test(NAME "cli: ${title}" COMMAND bash ${PILCO_CLI_TEST_SCRIPT} $<TARGET_FILE:pilco> ${ARGN}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("cli: ${title}" PROPERTIES LABELS cli ENVIRONMENT_MODIFICATION "${PILCO_TEST_PATH}")
endfunction()

pilco_cli_test("--help lists every subcommand" help)
pilco_cli_test("an unknown option exits 2" unknown-option)
pilco_cli_test("an invalid option value exits 2" bad-value)
pilco_cli_test("a missing or unknown subcommand exits 2" no-subcommand)
pilco_cli_test("--version prints the version" version)
pilco_cli_test("check-gradients --horizon 3 passes" check-gradients)
pilco_cli_test("check-gradients reports a failed block with exit code 1" check-gradients-fail)
pilco_cli_test("--log-level controls the messages on stderr" log-level)
pilco_cli_test("check accepts every config and example and prints the effective scenario" check-scenarios)
pilco_cli_test("list prints every registered component with its parameters" list)
pilco_cli_test("the committed JSON Schema is what pilco schema prints" schema)
pilco_cli_test("rollout: the same seed gives the same file for every config" rollout-reproducible)
pilco_cli_test("rollout: --no-noise, --start, --actions, --policy, --horizon and bad requests" rollout-options)
pilco_cli_test("every broken scenario file exits 2 with its message and writes nothing" broken)
pilco_cli_test("train and predict: model files, diagnostics, held-out errors, bad trajectories" train-predict)
pilco_cli_test("learn and evaluate from hand-written model and policy files; bad files" learn-evaluate)
pilco_cli_test("report: a run, an unfinished run and an evaluate folder; bad folders and files write nothing" report)
pilco_cli_test("sweep: 2 settings x 2 seeds through GNU parallel, the summary, continuing, another sweep refused" sweep-parallel)
pilco_cli_test("sweep: the same sweep as a Slurm job array on a single-node Slurm started by the test" sweep-slurm)
pilco_cli_test("sweep: bad sweep files and --set overrides are refused with their field, nothing starts" sweep-bad)
pilco_cli_test("act and export: a run's controls, the C99 header, linear policies, bad states" export-act)
pilco_cli_test("ode plant: the pendulum and cart-pole as expressions roll out as the built-in plants; expression errors" ode-plant)
pilco_cli_test("external system: a run through the system's command, and by hand with recorded trials" external-system)
pilco_cli_test("a run gives the same bytes whatever the BLAS and OpenMP thread variables say" environment-independent)
pilco_cli_test("run: the run folder, one line per trial, --resume, Ctrl-C" run-resume)
pilco_cli_test("train and learn reproduce a run's model and policy (fresh starts included)" stages-reproduce-run)
pilco_cli_test("two runs into one folder: one runs, the other is refused; a running run cannot be resumed" concurrent-runs)
pilco_cli_test("no subcommand writes over one of its inputs, and outputs are checked before computing" outputs-are-not-inputs)
pilco_cli_test("evaluate leaves nothing stale of an earlier evaluation in its folder" evaluate-folder)
pilco_cli_test("failed writes to stdout, numeric options, devices and huge files" streams-and-options)
pilco_cli_test("data of another plant, absurd values, bad hyper-parameters and limits, cut trial files" bad-data)
if(TARGET pilco_bench)
  add_test(NAME "cli: pilco_bench --help explains its options and exits 0"
           COMMAND bash -c "set -o pipefail; \"$1\" --help | grep -q -- '--call'" _ $<TARGET_FILE:pilco_bench>)
  set_tests_properties("cli: pilco_bench --help explains its options and exits 0" PROPERTIES LABELS cli)
endif()

# ------------------------------------------------------------------------------------------------
# Scenario, sweep, policy and model files against their JSON Schemas, with a real validator
# (python3-jsonschema). Label: schema.
# ------------------------------------------------------------------------------------------------
# pilco_schema_test(TITLE SCHEMA [--expect-invalid] FILE...): the files against schemas/SCHEMA.
function(pilco_schema_test title schema)
  add_test(NAME "schema: ${title}"
           COMMAND ${PILCO_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schema/validate.py
                   ${PROJECT_SOURCE_DIR}/schemas/${schema}.schema.json ${ARGN})
  set_tests_properties("schema: ${title}" PROPERTIES LABELS schema)
endfunction()
block()
  file(GLOB pilco_scenario_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/*.yaml
       ${PROJECT_SOURCE_DIR}/examples/*.yaml)
  pilco_schema_test("every config and example validates" scenario ${pilco_scenario_files})
  file(GLOB pilco_sweep_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/sweeps/*.yaml)
  pilco_schema_test("every example sweep file validates" sweep ${pilco_sweep_files})
  # The broken files a schema can see (their "# schema: rejects" line); the others break
  # cross-field rules that only the loader checks (see each file's second line).
  file(GLOB pilco_broken_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/broken/*.yaml)
  set(pilco_schema_broken "")
  foreach(file ${pilco_broken_files})
    file(STRINGS ${file} marker REGEX "^# schema: rejects")
    if(marker)
      list(APPEND pilco_schema_broken ${file})
    endif()
  endforeach()
  pilco_schema_test("the broken files it can see are rejected" scenario --expect-invalid ${pilco_schema_broken})
  # Broken sweep files: the schema rejects each, as pilco sweep does (the CLI tests).
  file(GLOB pilco_broken_sweeps CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_sweeps/*.yaml)
  pilco_schema_test("broken sweep files are rejected" sweep --expect-invalid ${pilco_broken_sweeps})
  # Policy files: the readers' seed corpus (valid files of both types, block and flow style)
  # validates, and broken ones are rejected, as pilco's reader rejects each.
  file(GLOB pilco_policy_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/policy_file/*.yaml)
  pilco_schema_test("valid policy files validate" policy ${pilco_policy_files})
  file(GLOB pilco_broken_policies CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_policies/*.yaml)
  pilco_schema_test("broken policy files are rejected" policy --expect-invalid ${pilco_broken_policies})
  # Model files: the same, with the model reader's seed corpus (the reader's unit tests read
  # every broken model file too, and expect each refused).
  file(GLOB pilco_model_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/model_file/*.yaml)
  pilco_schema_test("valid model files validate" model ${pilco_model_files})
  file(GLOB pilco_broken_models CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_models/*.yaml)
  pilco_schema_test("broken model files are rejected" model --expect-invalid ${pilco_broken_models})
endblock()

# The learning-run harness (tests/learning): its statistics on hand-made run folders, and the
# harness end to end on one short iteration of two seeds. Label: harness. The long learning
# runs themselves are not part of ctest (see the README, "Testing").
add_test(NAME "harness: run statistics are right on hand-made run folders"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/learning/test_run_statistics.sh)
add_test(NAME "harness: learning_runs.sh runs seeds in parallel jobs and summarises them"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/learning/test_learning_runs.sh $<TARGET_FILE:pilco>)
set_tests_properties("harness: run statistics are right on hand-made run folders"
                     "harness: learning_runs.sh runs seeds in parallel jobs and summarises them"
                     PROPERTIES LABELS harness ENVIRONMENT_MODIFICATION "${PILCO_TEST_PATH}")

# ------------------------------------------------------------------------------------------------
# The report in a real browser (tests/browser): headless Chromium driven by playwright-core,
# pinned and fetched like the report's own libraries. Screenshots: build/<preset>/report-screenshots.
# Label: browser.
# ------------------------------------------------------------------------------------------------
pilco_web_asset(PLAYWRIGHT playwright-core 1.66.0
  56302d9afa08d04e6835879ab3b978b153726ebd90d1f5baed82d019d5d0818bc6e185760e2bed48345a2a756e26e45886a13a941b3f31babb0741442eea528c
  index.js)
get_filename_component(playwright_dir ${PLAYWRIGHT_FILE} DIRECTORY)
add_test(NAME "browser: reports of a run, an evaluation and a summary draw every chart and animate in Chromium"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_test.sh $<TARGET_FILE:pilco> ${playwright_dir}
                 ${CMAKE_BINARY_DIR}/report-screenshots
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties("browser: reports of a run, an evaluation and a summary draw every chart and animate in Chromium"
                     PROPERTIES LABELS browser TIMEOUT 300)

# ------------------------------------------------------------------------------------------------
# The library as a package (tests/package): install, find_package(pilco) and pkg-config from the
# example consumer in examples/consumer. Label: package.
# ------------------------------------------------------------------------------------------------
add_test(NAME "package: cmake --install, then examples/consumer builds against it (CMake and pkg-config)"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/install_test.sh ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties("package: cmake --install, then examples/consumer builds against it (CMake and pkg-config)"
                     PROPERTIES LABELS package TIMEOUT 600)
