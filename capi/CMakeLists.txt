# The C ABI (capi/fillerpack.h): only fpk_ symbols are exported from the shared library.
set(FPK_CAPI_SOURCES blend.cpp handle.cpp lifecycle.cpp setup.cpp state.cpp)
add_library(fillerpack SHARED ${FPK_CAPI_SOURCES})
target_link_libraries(fillerpack PRIVATE fillerpack_core)
target_include_directories(fillerpack PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
set_target_properties(fillerpack PROPERTIES C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON VERSION ${PROJECT_VERSION} SOVERSION ${FPK_ABI_VERSION}
                      PUBLIC_HEADER ${CMAKE_CURRENT_SOURCE_DIR}/fillerpack.h)
target_link_options(fillerpack PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map")
set_property(TARGET fillerpack APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)

# The same C ABI as a static library (libfillerpack.a) for hosts that link statically: it carries the
# core's objects, so the host needs only the C++ runtime and threads.
add_library(fillerpack_static STATIC ${FPK_CAPI_SOURCES} $<TARGET_OBJECTS:fillerpack_core>)
target_include_directories(fillerpack_static PRIVATE ${PROJECT_SOURCE_DIR}/lib
                           PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_compile_definitions(fillerpack_static PRIVATE FPK_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(fillerpack_static PRIVATE Threads::Threads)
set_target_properties(fillerpack_static PROPERTIES OUTPUT_NAME fillerpack PUBLIC_HEADER ${CMAKE_CURRENT_SOURCE_DIR}/fillerpack.h)
