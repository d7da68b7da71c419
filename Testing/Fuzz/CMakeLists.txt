# A short, fixed sample of the fuzz harness (the full run: Scripts/fuzz.sh --cases 10000). Every
# case must end in a result or a clear SparseVR error: a crash, hang or violation fails the test.
# Without the per-case time limit (--slow 0: no timed assertions in tests; the full run keeps it).
add_test(NAME fuzz.Sample
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_sparsevr.py"
    --plugin "$<TARGET_FILE:SparseVR>" --pvbatch "$<TARGET_FILE:ParaView::pvbatch>"
    --cases 100 --seed 11 --batch 50 --jobs 2 --case-timeout 60 --slow 0)
set_tests_properties(fuzz.Sample PROPERTIES
  LABELS "fuzz"
  TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "FAILED case"
  ENVIRONMENT "OMP_NUM_THREADS=1")
