# MAVLink v2 wire protocol and the driftless dialect: CRC, frames, encoder, parser with resync and
# the link budget. Heap-free and free of I/O, so the unit runs it as it is; the laptop tools read
# the stream with the same code.
#
# driftless_mavgen (a host program) reads docs/mavlink/driftless.xml with expat and writes the
# dialect header at build time. The XML we publish includes the full common.xml; our build
# resolves that include with docs/mavlink/common_subset.xml, which holds exactly the standard
# messages we use, field for field.
#
# The generator runs on the build machine. A host build builds it; a microcontroller build, which
# cannot run what it compiles, is given the host build's (DRIFTLESS_MAVGEN, cmake/mcu-build.sh).
if(DRIFTLESS_MCU)
  set(DRIFTLESS_MAVGEN "" CACHE FILEPATH "driftless_mavgen built for the build machine (the host build's bin/driftless_mavgen)")
  if(NOT EXISTS "${DRIFTLESS_MAVGEN}")
    message(FATAL_ERROR "a microcontroller build needs -DDRIFTLESS_MAVGEN=<host build>/bin/driftless_mavgen "
                        "(cmake/mcu-build.sh builds it first)")
  endif()
  set(driftless_mavgen_command ${DRIFTLESS_MAVGEN})
  set(driftless_mavgen_depends ${DRIFTLESS_MAVGEN})
else()
  find_package(EXPAT REQUIRED)
  add_executable(driftless_mavgen
    generator/mavgen_main.cpp
    generator/xml_reader.cpp
    generator/layout.cpp
    generator/header_writer.cpp)
  target_include_directories(driftless_mavgen PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(driftless_mavgen PRIVATE EXPAT::EXPAT)
  driftless_target_options(driftless_mavgen)
  set(driftless_mavgen_command driftless_mavgen)
  set(driftless_mavgen_depends driftless_mavgen)
endif()

set(DRIFTLESS_MAVLINK_XML_DIR ${PROJECT_SOURCE_DIR}/docs/mavlink)
set(DRIFTLESS_MAVLINK_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated/include)
set(DRIFTLESS_MAVLINK_DIALECT_HEADER ${DRIFTLESS_MAVLINK_GENERATED_DIR}/driftless/mavlink/dialect.hpp)

add_custom_command(
  OUTPUT ${DRIFTLESS_MAVLINK_DIALECT_HEADER}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${DRIFTLESS_MAVLINK_GENERATED_DIR}/driftless/mavlink
  COMMAND ${driftless_mavgen_command}
          --output ${DRIFTLESS_MAVLINK_DIALECT_HEADER}
          --include-override common.xml=${DRIFTLESS_MAVLINK_XML_DIR}/common_subset.xml
          ${DRIFTLESS_MAVLINK_XML_DIR}/driftless.xml
  DEPENDS ${driftless_mavgen_depends}
          ${DRIFTLESS_MAVLINK_XML_DIR}/driftless.xml
          ${DRIFTLESS_MAVLINK_XML_DIR}/common_subset.xml
  COMMENT "Generating MAVLink dialect header from docs/mavlink/driftless.xml"
  VERBATIM)

add_library(driftless_mavlink
  src/encoder.cpp
  src/parser.cpp
  src/link_budget.cpp
  src/signing.cpp
  src/sha256.cpp
  src/status_text.cpp
  ${DRIFTLESS_MAVLINK_DIALECT_HEADER})
add_library(driftless::mavlink ALIAS driftless_mavlink)
target_include_directories(driftless_mavlink PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${DRIFTLESS_MAVLINK_GENERATED_DIR})
driftless_target_options(driftless_mavlink)
