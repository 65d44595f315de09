# `imin replay` against real divergences, not edited hashes: a run of a copy of CityFlow's example is recorded,
# then an input or a recorded parameter is changed and the replay must name the first step and field where that
# change first acts:
#   - a flow that departs later (startTime 30 -> 50 s): `differs: input ... changed`, exit 1; with
#     --despite-changed-inputs, step 31 (the step from 30 s, where its first vehicle no longer appears), counters;
#   - a flow's vehicles with a lower maxSpeed (16.67 -> 12 m/s; they accelerate by 2 m/s per step from 0):
#     step 7, the first step that would have gone past 12 m/s, route_m (the first field of the step's motion);
#   - the IDM noise in the ring's run.log (0.3 -> 0.2 m/s^2): step 1, route_m;
#   - a shorter duration in the run.log: `differs: the log records 60 steps, the run has 30`.
# Usage: cmake -DPROGRAM=imin -DSOURCE_DIR=<repository> -DWORK_DIR=dir -P this
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/scenario")
set(IMIN ${PROGRAM})
include(${CMAKE_CURRENT_LIST_DIR}/run_imin.cmake)
function(expect pattern what)
  if(NOT output MATCHES "${pattern}")
    message(FATAL_ERROR "${what}: expected `${pattern}`, got:\n${output}")
  endif()
endfunction()

set(example "${SOURCE_DIR}/data/cityflow_example_1x1")
file(COPY "${example}/roadnet.json" DESTINATION "${WORK_DIR}/scenario")
file(READ "${example}/config.json" config)
string(JSON config SET "${config}" dir "\"\"")
file(WRITE "${WORK_DIR}/scenario/config.json" "${config}")
file(READ "${example}/flow.json" flows)
string(JSON flows SET "${flows}" 3 startTime 30)
set(flow_file "${WORK_DIR}/scenario/flow.json")
file(WRITE "${flow_file}" "${flows}")

run_imin(0 simulate --scenario "${WORK_DIR}/scenario/config.json" --driver cityflow --duration 120 --no-signal-plan
         --cameras none --out "${WORK_DIR}/run")
set(log "${WORK_DIR}/run/run.log")
run_imin(0 replay "${log}")
expect("^identical: 120 steps" "replay of the untouched run")

# A flow that departs later.
string(JSON later SET "${flows}" 3 startTime 50)
file(WRITE "${flow_file}" "${later}")
run_imin(1 replay "${log}")
expect("^differs: input [^ ]*/scenario/flow.json changed \\(recorded [0-9a-f]+, now [0-9a-f]+\\)\n$" "changed flow")
run_imin(1 replay --despite-changed-inputs "${log}")
expect("^note: input [^ ]*/scenario/flow.json changed \\(recorded [0-9a-f]+, now [0-9a-f]+\\)\ndiffers: step 31, field counters "
       "flow departing later")

# A vehicle parameter of one flow.
string(JSON slower SET "${flows}" 0 vehicle maxSpeed 12.0)
file(WRITE "${flow_file}" "${slower}")
run_imin(1 replay --despite-changed-inputs "${log}")
expect("\ndiffers: step 7, field route_m " "lower maxSpeed")

file(WRITE "${flow_file}" "${flows}")
run_imin(0 replay "${log}")
expect("^identical: 120 steps" "replay after restoring the flow")

# Parameters recorded in the run.log itself: a driver parameter, the duration.
run_imin(0 simulate --scenario ring --driver idm --idm-spread 0.1 --idm-noise 0.3 --duration 60 --out "${WORK_DIR}/ring")
file(READ "${WORK_DIR}/ring/run.log" ring_log)
string(REGEX REPLACE "\nidm_noise_mps2 0.3\n" "\nidm_noise_mps2 0.2\n" noise_log "${ring_log}")
if(noise_log STREQUAL ring_log)
  message(FATAL_ERROR "no `idm_noise_mps2 0.3` line in ${WORK_DIR}/ring/run.log")
endif()
file(WRITE "${WORK_DIR}/noise.log" "${noise_log}")
run_imin(1 replay "${WORK_DIR}/noise.log")
expect("^differs: step 1, field route_m " "changed IDM noise")
string(REGEX REPLACE "\nduration_s 60\n" "\nduration_s 30\n" short_log "${ring_log}")
file(WRITE "${WORK_DIR}/short.log" "${short_log}")
run_imin(1 replay "${WORK_DIR}/short.log")
expect("^differs: the log records 60 steps, the run has 30\n$" "shorter duration")
message(STATUS "ok: replay names the input that changed and the first step and field each change acts on")
