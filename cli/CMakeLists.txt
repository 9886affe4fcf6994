# The command line: options and commands live in a library (testable, reusable); main only calls it.
uavcover_library(uavcover_cli
  SOURCES app.cpp options.cpp number_option.cpp progress.cpp interrupt.cpp
          solve_command.cpp info_command.cpp validate_command.cpp experiment_commands.cpp
          generate_command.cpp data_command.cpp report_command.cpp
  DEPENDS uavcover_experiments CLI11::CLI11)

add_executable(uavcover main.cpp)
target_link_libraries(uavcover PRIVATE uavcover_cli)
uavcover_target_defaults(uavcover)
# The binary sits at the top of the build folder: build/uavcover.
set_target_properties(uavcover PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
