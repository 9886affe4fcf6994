uavcover_add_test(test_experiments SOURCES test_chao_benchmark.cpp test_job_pool.cpp test_reproduce.cpp
  test_shard_manifest.cpp test_compare.cpp chao_fixture.h
  DEPENDS uavcover_experiments TIMEOUT 600)
uavcover_add_test(test_interrupted_runs SOURCES test_interrupted_runs.cpp test_output_batch.cpp DEPENDS uavcover_experiments TIMEOUT 300)
# The time-to-target figures of benchmark chao (issue 16's chart).
uavcover_add_test(test_time_to_target SOURCES test_time_to_target.cpp chao_fixture.h DEPENDS uavcover_experiments)
