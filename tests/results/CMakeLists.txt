# scripts/results.py (docs/results-data.md), on the project's Python (TACTUS_PYTHON: .venv,
# with PyYAML, from scripts/bootstrap.sh).

# Its unit tests, the check that the docs' generated tables match results/data,
# and the guard's own test: the guard must fail on a changed result.
add_test(NAME results_test
  COMMAND ${TACTUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/results_test.py $<TARGET_FILE:tactus_cli>)
set_tests_properties(results_test PROPERTIES LABELS "results" TIMEOUT 300)

# The CI guard: the guard seed of every family of published results, rerun and
# compared with results/data within the tolerances of results/families.yaml.
add_test(NAME results_guard
  COMMAND ${TACTUS_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/results.py guard
          --tactus $<TARGET_FILE:tactus_cli> --jobs 1)
set_tests_properties(results_guard PROPERTIES LABELS "results" TIMEOUT 900)
