# MAVLink v2 wire protocol and the driftless dialect: CRC, frames, encoder, parser with resync and
# the link budget. Heap-free and free of I/O, so the unit runs it as it is; the laptop tools read
# the stream with the same code.
#
# driftless_mavgen (a host program) reads docs/mavlink/driftless.xml with expat and writes the
# dialect header at build time. The XML we publish includes the full common.xml; our build
# resolves that include with docs/mavlink/common_subset.xml, which holds exactly the standard
# messages we use, field for field.
find_package(EXPAT REQUIRED)
# SHA-256 for message signing: nettle keeps its state in the caller's struct (no heap). Found by
# header and library, not pkg-config, so a build whose pkg-config sees nothing still finds it.
find_path(NETTLE_INCLUDE_DIR nettle/sha2.h)
find_library(NETTLE_LIBRARY nettle)
if(NOT NETTLE_INCLUDE_DIR OR NOT NETTLE_LIBRARY)
  message(FATAL_ERROR "nettle (SHA-256 for MAVLink signing) was not found: install nettle-dev "
                      "(cmake/debian-packages.txt; for a cross build the board's nettle-dev:ARCH)")
endif()
add_library(driftless_nettle INTERFACE)
target_include_directories(driftless_nettle INTERFACE ${NETTLE_INCLUDE_DIR})
target_link_libraries(driftless_nettle INTERFACE ${NETTLE_LIBRARY})

add_executable(driftless_mavgen
  generator/mavgen_main.cpp
  generator/xml_reader.cpp
  generator/layout.cpp
  generator/header_writer.cpp)
target_include_directories(driftless_mavgen PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(driftless_mavgen PRIVATE EXPAT::EXPAT)
driftless_target_options(driftless_mavgen)

set(DRIFTLESS_MAVLINK_XML_DIR ${PROJECT_SOURCE_DIR}/docs/mavlink)
set(DRIFTLESS_MAVLINK_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated/include)
set(DRIFTLESS_MAVLINK_DIALECT_HEADER ${DRIFTLESS_MAVLINK_GENERATED_DIR}/driftless/mavlink/dialect.hpp)

add_custom_command(
  OUTPUT ${DRIFTLESS_MAVLINK_DIALECT_HEADER}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${DRIFTLESS_MAVLINK_GENERATED_DIR}/driftless/mavlink
  COMMAND driftless_mavgen
          --output ${DRIFTLESS_MAVLINK_DIALECT_HEADER}
          --include-override common.xml=${DRIFTLESS_MAVLINK_XML_DIR}/common_subset.xml
          ${DRIFTLESS_MAVLINK_XML_DIR}/driftless.xml
  DEPENDS driftless_mavgen
          ${DRIFTLESS_MAVLINK_XML_DIR}/driftless.xml
          ${DRIFTLESS_MAVLINK_XML_DIR}/common_subset.xml
  COMMENT "Generating MAVLink dialect header from docs/mavlink/driftless.xml"
  VERBATIM)

add_library(driftless_mavlink
  src/encoder.cpp
  src/parser.cpp
  src/link_budget.cpp
  src/signing.cpp
  ${DRIFTLESS_MAVLINK_DIALECT_HEADER})
add_library(driftless::mavlink ALIAS driftless_mavlink)
target_include_directories(driftless_mavlink PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${DRIFTLESS_MAVLINK_GENERATED_DIR})
target_link_libraries(driftless_mavlink PUBLIC driftless_nettle)
driftless_target_options(driftless_mavlink)
