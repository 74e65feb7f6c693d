# driftless-recv: watch and record the unit's MAVLink stream (serial port, pseudo-terminal or file),
# and with --serve show it live in a browser.
option(DRIFTLESS_LIVE_VIEW
       "driftless-recv --serve: the live page (cpp-httplib, and npm to fetch the charting library at build time)" ON)

# The program's parts that tests exercise directly.
add_library(driftless_recv_parts STATIC
  src/status_line.cpp
  src/output_flag_names.cpp
  src/live_feed.cpp
  src/serve_address.cpp)
target_include_directories(driftless_recv_parts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(driftless_recv_parts PUBLIC driftless::runfiles PRIVATE driftless::unit_config fmt::fmt)
driftless_target_options(driftless_recv_parts)
add_library(driftless::recv_parts ALIAS driftless_recv_parts)

add_executable(driftless-recv
  src/main.cpp
  src/port_receiver.cpp
  src/run_recorder.cpp
  src/receive_summary.cpp
  src/signature_gate.cpp
  src/command_sender.cpp
  src/stop_signal.cpp)
target_link_libraries(driftless-recv PRIVATE driftless::recv_parts driftless::runfiles driftless::hal_posix driftless::cli
  driftless::unit_config)
driftless_target_options(driftless-recv)

if(DRIFTLESS_LIVE_VIEW)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(cpp_httplib IMPORTED_TARGET GLOBAL cpp-httplib)
  if(NOT cpp_httplib_FOUND)
    message(FATAL_ERROR "driftless-recv's live view needs cpp-httplib (Debian: sudo apt-get install libcpp-httplib-dev), "
                        "or configure with -DDRIFTLESS_LIVE_VIEW=OFF")
  endif()
  find_program(DRIFTLESS_NPM_EXECUTABLE NAMES npm)
  if(NOT DRIFTLESS_NPM_EXECUTABLE)
    message(FATAL_ERROR "driftless-recv's live view needs npm at build time to fetch its charting library "
                        "(Debian: sudo apt-get install npm), or configure with -DDRIFTLESS_LIVE_VIEW=OFF")
  endif()
  # The charting library, exactly as package-lock.json pins it, installed into the build folder.
  set(web_vendor ${CMAKE_CURRENT_BINARY_DIR}/web-vendor)
  set(uplot_dist ${web_vendor}/node_modules/uplot/dist)
  add_custom_command(
    OUTPUT ${uplot_dist}/uPlot.iife.min.js ${uplot_dist}/uPlot.min.css
    COMMAND ${CMAKE_COMMAND} -E make_directory ${web_vendor}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/web/package.json
            ${CMAKE_CURRENT_SOURCE_DIR}/web/package-lock.json ${web_vendor}
    COMMAND ${DRIFTLESS_NPM_EXECUTABLE} ci --prefix ${web_vendor} --no-audit --no-fund --ignore-scripts --loglevel=error
    DEPENDS web/package.json web/package-lock.json
    COMMENT "npm ci: the live page's charting library (uPlot)"
    VERBATIM)
  set(web_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
  set(web_dir ${CMAKE_CURRENT_SOURCE_DIR}/web)
  add_custom_command(
    OUTPUT ${web_assets_cpp}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${web_assets_cpp}
            "-DASSETS=/=html=${web_dir}/index.html|/live.js=js=${web_dir}/live.js|/live.css=css=${web_dir}/live.css|/uPlot.iife.min.js=js=${uplot_dist}/uPlot.iife.min.js|/uPlot.min.css=css=${uplot_dist}/uPlot.min.css"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web_assets.cmake
    DEPENDS embed_web_assets.cmake web/index.html web/live.js web/live.css ${uplot_dist}/uPlot.iife.min.js
            ${uplot_dist}/uPlot.min.css
    COMMENT "Embedding the live page into driftless-recv"
    VERBATIM)
  target_sources(driftless-recv PRIVATE src/live_view_httplib.cpp ${web_assets_cpp})
  find_package(Threads REQUIRED)
  target_link_libraries(driftless-recv PRIVATE PkgConfig::cpp_httplib Threads::Threads)
else()
  target_sources(driftless-recv PRIVATE src/live_view_absent.cpp)
endif()
