# Warnings are bugs: every project target gets the same strict set, and -Werror unless a
# developer explicitly turns it off for a local experiment.
option(DRIFTLESS_WERROR "Treat compiler warnings as errors" ON)
option(DRIFTLESS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

function(driftless_target_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast
                         -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough)
  # No fused multiply-add unless the source writes one: GCC contracts a*b+c by default wherever the
  # target has an FMA (Cortex-M4F, arm64), and a rounding that differs by target would make the
  # microcontroller's stream differ from the host's for the same seed (tests/mcu).
  target_compile_options(${target} PRIVATE -ffp-contract=off)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12.2 (Debian 12) SLP-vectorizes a double -> float -> double round trip into plain
    # copies on two of three lanes once it is inlined: wrong code, found because the firmware
    # fed its estimator unrounded values that no replay of the float stream could reproduce.
    # tests/firmware/float_rounding_test.cpp keeps it from coming back.
    target_compile_options(${target} PRIVATE -fno-tree-slp-vectorize)
  endif()
  if(DRIFTLESS_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(DRIFTLESS_SANITIZE)
  # -O1: the sanitizers check the same, and Eigen at -O0 makes the 10^6-step tests take minutes.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
