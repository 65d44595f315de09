# kernel: the simulator. May include hal/, nn/, Eigen (fixed sizes or Map) and, in one file, SUNDIALS.
if(NOT TARGET SUNDIALS::arkode_shared)
  find_package(SUNDIALS 6.4 REQUIRED)
endif()

add_library(imin_kernel STATIC
  src/canonical_hash.cpp
  src/random/samplers.cpp
  src/model/geometry.cpp
  src/model/camera_options.cpp
  src/model/cameras.cpp
  src/model/capacity.cpp
  src/model/lanes.cpp
  src/model/model_builder.cpp
  src/model/paths.cpp
  src/model/signals.cpp
  src/model/spawn_schedule.cpp
  src/state.cpp
  src/state_hash.cpp
  src/step/simulator.cpp
  src/step/sense.cpp
  src/step/conflicts.cpp
  src/step/integrate.cpp
  src/step/resolve.cpp
  src/dynamics/integrator.cpp
  src/dynamics/ideal_rk4.cpp
  src/drivers/driver_for.cpp
  src/drivers/cityflow_driver.cpp
  src/drivers/krauss_driver.cpp
  src/drivers/idm_driver.cpp
  src/drivers/replay_driver.cpp
  src/drivers/policy_driver.cpp
  src/drivers/policy_input.cpp
  src/scenarios/builtin_scenarios.cpp
  src/scenarios/scenario_realisation.cpp
)
add_library(imin::kernel ALIAS imin_kernel)
target_include_directories(imin_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(imin_kernel PUBLIC imin::nn imin::hal imin::elementary Eigen3::Eigen PRIVATE SUNDIALS::arkode_shared)
imin_target_defaults(imin_kernel)

add_subdirectory(spec)
