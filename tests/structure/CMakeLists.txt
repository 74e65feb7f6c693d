add_test(NAME structure.include_boundaries
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_boundaries.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(structure.include_boundaries PROPERTIES LABELS structure)

add_test(NAME structure.configures_without_hardware
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/without-hardware
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/configure_without_hardware.cmake)
set_tests_properties(structure.configures_without_hardware PROPERTIES LABELS structure TIMEOUT 300)
