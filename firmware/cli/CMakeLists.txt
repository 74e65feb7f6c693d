# The command-line conventions every driftless program shares: one parser call, one set of exit
# statuses, one way to stop with a message (cli.hpp), numeric option checks that refuse NaN and
# infinity (number_checks.hpp), and the configuration-loading step
# (unit_config_step.hpp), and --version with the git commit (version.hpp).
set(driftless_version_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp)
# Runs at every build: the commit changes without CMake being re-run.
add_custom_target(driftless_version_stamp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${driftless_version_cpp}
          -DPROJECT_VERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/version-stamp.cmake
  BYPRODUCTS ${driftless_version_cpp}
  COMMENT "Stamping the version with the git commit"
  VERBATIM)
add_library(driftless_cli STATIC src/cli.cpp src/number_checks.cpp src/unit_config_step.cpp ${driftless_version_cpp})
add_dependencies(driftless_cli driftless_version_stamp)
add_library(driftless::cli ALIAS driftless_cli)
target_include_directories(driftless_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(driftless_cli PUBLIC CLI11::CLI11 driftless::unit_config PRIVATE fmt::fmt)
driftless_target_options(driftless_cli)
