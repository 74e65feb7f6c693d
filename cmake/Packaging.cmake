# A Debian package per architecture (cpack -G DEB in a native or cross build folder):
# the programs, /etc/driftless/driftless.toml (a conffile), a hardened systemd unit running
# the firmware as the unprivileged user `driftless`, udev rules for its devices, and the
# maintainer scripts that create that user and its groups (i2c, gpio, dialout, plugdev).
include(GNUInstallDirs)

set(_driftless_programs driftless driftless-recv driftless-replay driftless-pair-recording driftless-report driftless-allan
                        driftless-calibrate driftless-calibration-page)
foreach(program ${_driftless_programs})
  if(TARGET ${program})
    install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
  endif()
endforeach()

set(_packaging ${PROJECT_SOURCE_DIR}/firmware/packaging)
install(FILES ${PROJECT_SOURCE_DIR}/firmware/config/driftless.toml DESTINATION /etc/driftless COMPONENT runtime)
install(FILES ${_packaging}/driftless.service DESTINATION /lib/systemd/system COMPONENT runtime)
install(FILES ${_packaging}/60-driftless.rules DESTINATION /lib/udev/rules.d COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/docs/hardware.md ${PROJECT_SOURCE_DIR}/docs/calibration.md DESTINATION ${CMAKE_INSTALL_DOCDIR}
        COMPONENT runtime OPTIONAL)

# Debian names for the target architecture.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  set(_deb_arch arm64)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^arm")
  set(_deb_arch armhf)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  set(_deb_arch amd64)
else()
  set(_deb_arch ${CMAKE_SYSTEM_PROCESSOR})
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME driftless)
set(CPACK_PACKAGE_VENDOR "driftless")
set(CPACK_PACKAGE_CONTACT "driftless maintainers <driftless@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${_deb_arch})
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Firmware and host tools for a rotating dual-IMU unit (TNO DriftLess method).\nRuns two MPU6050s flipped by hobby servos on a Linux board (i2c-dev, libgpiod,\nsysfs PWM or a PCA9685) or a laptop with an MCP2221A USB bridge, estimating\nthe gyro and accelerometer biases with a Kalman filter.")
# Shared-library dependencies from dpkg-shlibdeps (dpkg-dev, part of build-essential), cross
# builds too: it reads each binary's ELF class and machine and finds the target's libraries in
# their multiarch folders, which the cross -dev packages installed.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "adduser")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${_packaging}/postinst ${_packaging}/prerm ${_packaging}/postrm ${_packaging}/conffiles)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
