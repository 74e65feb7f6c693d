# Cross build for Debian arm64 with Debian's cross compiler (aarch64-linux-gnu-g++) and multiarch -dev packages:
#   dpkg --add-architecture arm64 && apt-get update
#   apt-get install g++-aarch64-linux-gnu libgpiod-dev:arm64 libhidapi-dev:arm64 libfmt-dev:arm64 libtomlplusplus-dev:arm64 \
#     libexpat1-dev:arm64 nettle-dev:arm64 libsystemd-dev:arm64 libgtest-dev:arm64 libgmock-dev:arm64 qemu-user
# Target programs that the build runs (the MAVLink generator, test discovery) and ctest run
# under qemu-aarch64. Its -L prefix is / so that the loader is the multiarch one (/lib/ld-linux-aarch64.so.1,
# from libc6:arm64) that matches the multiarch libc.so.6 the programs load: with
# -L /usr/aarch64-linux-gnu the cross package's older ld.so would pair with the newer
# multiarch libc (GLIBC_PRIVATE differs between Debian point releases) and pthread_create hangs.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

# Multiarch: the target's libraries are in /usr/lib/aarch64-linux-gnu, its own headers beside the host's.
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig)
set(ENV{PKG_CONFIG_PATH} "")

set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64;-L;/)
