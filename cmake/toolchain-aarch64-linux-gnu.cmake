# Cross toolchain for aarch64 Linux (Debian's g++-aarch64-linux-gnu), run under qemu-aarch64 (Debian's qemu-user):
# the cross-architecture check of tests/cross/ builds the kernel, nn/ and the learner with it. Eigen,
# nlohmann-json and SUNDIALS's headers are the host's (they are the same for every architecture); SUNDIALS's
# library is Debian's arm64 runtime (libsundials-arkode5:arm64, multiarch), found by cmake/CrossDependencies.cmake.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /usr/aarch64-linux-gnu)

set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
