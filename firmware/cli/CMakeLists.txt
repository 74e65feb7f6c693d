# The command-line conventions every driftless program shares: one parser call, one set of exit
# statuses, one way to stop with a message (cli.hpp), numeric option checks that refuse NaN and
# infinity (number_checks.hpp), and the configuration-loading step
# (unit_config_step.hpp).
add_library(driftless_cli STATIC src/cli.cpp src/number_checks.cpp src/unit_config_step.cpp)
add_library(driftless::cli ALIAS driftless_cli)
target_include_directories(driftless_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(driftless_cli PUBLIC CLI11::CLI11 driftless::unit_config PRIVATE fmt::fmt)
driftless_target_options(driftless_cli)
