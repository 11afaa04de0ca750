# Cross build for s390x Linux (big-endian) with Debian's g++-s390x-linux-gnu, tests under qemu-s390x-static.
set(CMAKE_SYSTEM_PROCESSOR s390x)
include(${CMAKE_CURRENT_LIST_DIR}/toolchain-linux-gnu-cross.cmake)
