# Every solver's exact output on a fixed set of cases, compared with tests/data/golden/*.json.
uavcover_add_test(test_golden
  SOURCES test_golden.cpp
  DEPENDS uavcover_solvers uavcover_instances uavcover_validation
  TIMEOUT 600
  LABELS golden)
