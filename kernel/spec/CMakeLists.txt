# kernel/spec: the build-phase loaders (CityFlow JSON, signal plans) that turn files into the kernel's spec structs.
# A target of its own so the run-phase kernel compiles and links without a JSON parser.
if(NOT TARGET nlohmann_json::nlohmann_json)
  find_package(nlohmann_json 3.10 REQUIRED)
endif()

add_library(imin_kernel_spec STATIC
  src/json_field.cpp
  src/rapidjson_number.cpp
  src/cityflow_roadnet.cpp
  src/cityflow_flow.cpp
  src/signal_plan.cpp
  src/cityflow_scenario.cpp
  src/route_planner.cpp
  src/scenario_catalog.cpp
)
add_library(imin::kernel_spec ALIAS imin_kernel_spec)
target_include_directories(imin_kernel_spec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(imin_kernel_spec PUBLIC imin::kernel PRIVATE nlohmann_json::nlohmann_json)
imin_target_defaults(imin_kernel_spec)
target_compile_definitions(imin_kernel_spec PRIVATE IMIN_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
