# Laptop-side and analysis programs, and the MAVLink wire-protocol library they share with
# the firmware.
foreach(part csv mavlink allan runfiles recv replay report calibrate bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
