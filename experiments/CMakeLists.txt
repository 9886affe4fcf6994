# Experiment runners behind the CLI's commands: validated solver runs, the paper reproduction,
# heuristic-vs-optimal comparisons and the Chao benchmark.
uavcover_library(uavcover_experiments
  SOURCES run.cpp output_batch.cpp job_pool.h paper_tables.cpp chao_catalogue.cpp chao_benchmark.cpp shard.cpp shard_manifest.cpp
    reproduce.cpp readings.cpp readings_shard.cpp compare.cpp time_to_target.cpp
  DEPENDS uavcover_reports uavcover_solvers uavcover_validation uavcover_instances)

# The paper's published figures (data/karakaya2014_figures.csv) are compiled in; editing the CSV
# re-runs CMake.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/data/karakaya2014_figures.csv UAVCOVER_PAPER_FIGURES)
configure_file(paper_figures.inc.in ${CMAKE_CURRENT_BINARY_DIR}/generated/paper_figures.inc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS data/karakaya2014_figures.csv)
target_include_directories(uavcover_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
