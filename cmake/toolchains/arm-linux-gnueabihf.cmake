# Cross build for Debian armhf with Debian's cross compiler (arm-linux-gnueabihf-g++) and multiarch -dev packages:
#   dpkg --add-architecture armhf && apt-get update
#   apt-get install g++-arm-linux-gnueabihf libgpiod-dev:armhf libhidapi-dev:armhf libfmt-dev:armhf libtomlplusplus-dev:armhf \
#     libexpat1-dev:armhf nettle-dev:armhf libsystemd-dev:armhf libgtest-dev:armhf libgmock-dev:armhf qemu-user
# Target programs that the build runs (the MAVLink generator, test discovery) and ctest run
# under qemu-arm. Its -L prefix is / so that the loader is the multiarch one (/lib/ld-linux-armhf.so.3,
# from libc6:armhf) that matches the multiarch libc.so.6 the programs load: with
# -L /usr/arm-linux-gnueabihf the cross package's older ld.so would pair with the newer
# multiarch libc (GLIBC_PRIVATE differs between Debian point releases) and pthread_create hangs.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabihf-g++)
set(CMAKE_LIBRARY_ARCHITECTURE arm-linux-gnueabihf)

# Multiarch: the target's libraries are in /usr/lib/arm-linux-gnueabihf, its own headers beside the host's.
set(CMAKE_FIND_ROOT_PATH /usr/arm-linux-gnueabihf)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/arm-linux-gnueabihf/pkgconfig:/usr/share/pkgconfig)
set(ENV{PKG_CONFIG_PATH} "")

set(CMAKE_CROSSCOMPILING_EMULATOR qemu-arm;-L;/)
