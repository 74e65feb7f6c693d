# The simulated unit: register-level chip models, servo dynamics, a physical world and a
# virtual clock, behind the hal/ interfaces. It never links firmware, drivers or estimator.
file(GLOB DRIFTLESS_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(driftless_sim_hal STATIC ${DRIFTLESS_SIM_SOURCES})
add_library(driftless::sim_hal ALIAS driftless_sim_hal)
target_include_directories(driftless_sim_hal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(driftless_sim_hal PUBLIC driftless::hal Eigen3::Eigen)
driftless_target_options(driftless_sim_hal)
# Its configuration checks throw; the microcontroller build has exceptions off everywhere else.
if(DRIFTLESS_MCU)
  target_compile_options(driftless_sim_hal PRIVATE -fexceptions)
endif()
