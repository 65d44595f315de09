# hal: the platform seams (log sink, monotonic clock, fatal stop). libc only; one backend per platform.
if(IMIN_EMBEDDED)
  set(imin_hal_backend bare/log_bare.cpp bare/clock_bare.cpp bare/fatal_bare.cpp)
else()
  # Files exist only on a host; the bare backend has no file seam.
  set(imin_hal_backend host/log_host.cpp host/clock_host.cpp host/fatal_host.cpp host/file_host.cpp)
endif()

add_library(imin_hal STATIC log_format.cpp ${imin_hal_backend})
add_library(imin::hal ALIAS imin_hal)
target_include_directories(imin_hal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
imin_target_defaults(imin_hal)
