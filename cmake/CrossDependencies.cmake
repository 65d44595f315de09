# The header-only and prebuilt dependencies of a cross build (cmake/toolchain-aarch64-linux-gnu.cmake), as the
# imported targets the tree links: the host's /usr/include holds the host's C library too, so the cross compiler
# sees only the folders it needs, through links in a staging folder of the build; SUNDIALS's arkode library is
# Debian's arm64 runtime from /usr/lib/aarch64-linux-gnu.
set(imin_cross_include ${CMAKE_BINARY_DIR}/cross-include)
file(MAKE_DIRECTORY ${imin_cross_include})
foreach(folder nlohmann arkode sundials nvector sunlinsol sunmatrix sunnonlinsol sunmemory)
  if(EXISTS /usr/include/${folder} AND NOT EXISTS ${imin_cross_include}/${folder})
    file(CREATE_LINK /usr/include/${folder} ${imin_cross_include}/${folder} SYMBOLIC)
  endif()
endforeach()

add_library(Eigen3::Eigen INTERFACE IMPORTED)
set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_INCLUDE_DIRECTORIES /usr/include/eigen3)
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
set_target_properties(nlohmann_json::nlohmann_json PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${imin_cross_include})

set(IMIN_CROSS_ARKODE /usr/lib/${CMAKE_SYSTEM_PROCESSOR}-linux-gnu/libsundials_arkode.so.5
    CACHE FILEPATH "SUNDIALS's arkode library for the target")
if(NOT EXISTS ${IMIN_CROSS_ARKODE})
  message(FATAL_ERROR "${IMIN_CROSS_ARKODE}: not found; install Debian's libsundials-arkode5:arm64 "
                      "(tools/install-deps cross)")
endif()
add_library(SUNDIALS::arkode_shared SHARED IMPORTED)
set_target_properties(SUNDIALS::arkode_shared PROPERTIES IMPORTED_LOCATION ${IMIN_CROSS_ARKODE}
                                                         INTERFACE_INCLUDE_DIRECTORIES ${imin_cross_include})
