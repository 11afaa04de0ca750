# Checkpoints that cross platforms (tests/portability/). In a cross build, FPK_NATIVE_FILLERPACK names a
# fillerpack built for the machine that runs the build (normally x86-64): checkpoints written by either
# binary must resume under the other to the uninterrupted run's state hash.
set(FPK_NATIVE_FILLERPACK "" CACHE FILEPATH "Cross builds: a fillerpack of the build machine, for the checkpoint round trip")
find_package(Python3 COMPONENTS Interpreter QUIET)
if(CMAKE_CROSSCOMPILING AND FPK_NATIVE_FILLERPACK AND Python3_Interpreter_FOUND)
  add_test(NAME checkpoint_crosses_platforms
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/checkpoint_round_trip.py
           --native ${FPK_NATIVE_FILLERPACK} --cross "${CMAKE_CROSSCOMPILING_EMULATOR}" $<TARGET_FILE:fillerpack_cli>
           --scene ${PROJECT_SOURCE_DIR}/tests/data/hosts.scene --work ${CMAKE_CURRENT_BINARY_DIR}/portability_work)
  set_tests_properties(checkpoint_crosses_platforms PROPERTIES TIMEOUT 1200)
elseif(CMAKE_CROSSCOMPILING)
  message(STATUS "FPK_NATIVE_FILLERPACK not set: the checkpoint round trip with the build machine is not run")
endif()
