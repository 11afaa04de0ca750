# The C ABI (capi/fillerpack.h): only fpk_ symbols are exported from the shared library.
add_library(fillerpack SHARED fillerpack.cpp)
target_compile_definitions(fillerpack PRIVATE FPK_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(fillerpack PRIVATE fillerpack_core)
target_include_directories(fillerpack PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(fillerpack PROPERTIES C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON VERSION ${PROJECT_VERSION} SOVERSION 0)
