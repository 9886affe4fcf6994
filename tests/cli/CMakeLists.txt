uavcover_add_test(test_cli SOURCES test_cli.cpp cli_runner.h DEPENDS uavcover_validation uavcover_instances
  TIMEOUT 600)
add_dependencies(test_cli uavcover)
uavcover_add_test(test_cli_outputs SOURCES test_cli_outputs.cpp cli_runner.h DEPENDS uavcover_instances TIMEOUT 600)
add_dependencies(test_cli_outputs uavcover)
# The solver promises seen from the command line: fleet cap, bounds on explicit matrices.
uavcover_add_test(test_cli_solvers SOURCES test_cli_solvers.cpp cli_runner.h DEPENDS uavcover_validation
  TIMEOUT 300)
add_dependencies(test_cli_solvers uavcover)
# Solver flags generated from the parameter declarations.
uavcover_add_test(test_cli_parameters SOURCES test_cli_parameters.cpp cli_runner.h DEPENDS uavcover_solvers
  TIMEOUT 300)
add_dependencies(test_cli_parameters uavcover)
# report ttt and the benchmark's time-to-target files.
uavcover_add_test(test_cli_report SOURCES test_cli_report.cpp cli_runner.h DEPENDS uavcover_instances TIMEOUT 300)
add_dependencies(test_cli_report uavcover)
