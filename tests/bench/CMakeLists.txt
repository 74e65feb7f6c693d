# The bench's own machinery (tools/bench), tested where it can go wrong without a figure showing it.
driftless_add_gtest(bench_tests
  SOURCES truth_history_test.cpp oracle_fitted_test.cpp link_errors_test.cpp fault_campaign_test.cpp
  LIBS driftless_bench_runs
  LABELS bench)
