# Cross build for s390x Linux with Debian's g++-s390x-linux-gnu; tests run under qemu-s390x-static
# (Debian's qemu-user-static), which CTest and gtest_discover_tests call through CMAKE_CROSSCOMPILING_EMULATOR.
# How to use it: README.md, "Other compilers and CPUs".
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR s390x)
set(CMAKE_C_COMPILER s390x-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER s390x-linux-gnu-g++)
set(FPK_CROSS_SYSROOT /usr/s390x-linux-gnu)
set(CMAKE_FIND_ROOT_PATH ${FPK_CROSS_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-s390x-static -L ${FPK_CROSS_SYSROOT})
