# A host project that uses an installed fillerpack the way users do: find_package, then link the
# shared and the static C ABI library. The C host test is the program.
cmake_minimum_required(VERSION 3.20)
project(fillerpack_consumer C)
find_package(fillerpack 0.3 REQUIRED)
set(host ${CMAKE_CURRENT_LIST_DIR}/../../capi/host_test.c)
add_executable(consumer_shared ${host})
target_include_directories(consumer_shared PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../../capi)
target_link_libraries(consumer_shared PRIVATE fillerpack::fillerpack m)
add_executable(consumer_static ${host})
target_include_directories(consumer_static PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../../capi)
target_link_libraries(consumer_static PRIVATE fillerpack::fillerpack_static stdc++ m)
