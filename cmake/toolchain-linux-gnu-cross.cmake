# The part every cross toolchain file shares: Debian's <arch>-linux-gnu compilers and sysroot, and the
# qemu-<arch>-static (Debian's qemu-user-static) that CTest and gtest_discover_tests run the tests under,
# through CMAKE_CROSSCOMPILING_EMULATOR. The including file sets CMAKE_SYSTEM_PROCESSOR to <arch> first.
# How to use them: README.md, "Other compilers and CPUs".
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_C_COMPILER ${CMAKE_SYSTEM_PROCESSOR}-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER ${CMAKE_SYSTEM_PROCESSOR}-linux-gnu-g++)
set(FPK_CROSS_SYSROOT /usr/${CMAKE_SYSTEM_PROCESSOR}-linux-gnu)
set(CMAKE_FIND_ROOT_PATH ${FPK_CROSS_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-${CMAKE_SYSTEM_PROCESSOR}-static -L ${FPK_CROSS_SYSROOT})
