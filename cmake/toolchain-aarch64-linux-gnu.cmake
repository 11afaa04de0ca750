# Cross build for aarch64 Linux with Debian's g++-aarch64-linux-gnu, tests under qemu-aarch64-static.
set(CMAKE_SYSTEM_PROCESSOR aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/toolchain-linux-gnu-cross.cmake)
