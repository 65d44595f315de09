# `imin export` and `--driver policy` end to end: a test policy is quantized to an int16 .imn and to a C header,
# the quantized model drives the ring, and replay says identical; --calibrate-on adds a scenario's points; int8 and
# damaged models are refused.
# Usage: cmake -DIMIN=... -DMAKE_POLICY=... -DWORK_DIR=... -P export_and_policy.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include(${CMAKE_CURRENT_LIST_DIR}/run_imin.cmake)
execute_process(COMMAND ${MAKE_POLICY} "${WORK_DIR}/policy.imn" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "make_test_policy failed")
endif()
run_imin(0 export --model "${WORK_DIR}/policy.imn" --quantize int16 --format imn --out "${WORK_DIR}/policy_q16.imn")
if(NOT output MATCHES "layer 0: Q1.14 inputs, Q1.14 outputs \\(pre-activations reach [0-9.]+ on the box's points, bounded by [0-9.]+ on the box\\), requantising shift [0-9]+, worst-case accumulator [0-9]+ of 2\\^31")
  message(FATAL_ERROR "export did not report the layer scales: ${output}")
endif()
run_imin(0 export --model "${WORK_DIR}/policy_q16.imn" --format c-header --out "${WORK_DIR}/policy.h")
file(READ "${WORK_DIR}/policy.h" header)
if(NOT header MATCHES "static inline void imin_policy_infer\\(const int16_t\\* in, int16_t\\* out\\)")
  message(FATAL_ERROR "the header has no fixed-point entry point")
endif()
run_imin(0 simulate --scenario ring --driver policy --model "${WORK_DIR}/policy_q16.imn" --duration 60
         --out "${WORK_DIR}/run")
run_imin(0 replay "${WORK_DIR}/run/run.log")
if(NOT output MATCHES "^identical: 60 steps")
  message(FATAL_ERROR "replay of a policy run: ${output}")
endif()
# Calibration on a scenario: the policy's features in a run of the ring with its driver and in its own rollout.
run_imin(0 export --model "${WORK_DIR}/policy.imn" --quantize int16 --calibrate-on ring --format imn
         --out "${WORK_DIR}/policy_calibrated.imn")
if(NOT output MATCHES "calibration: [1-9][0-9]+ points from ring\n" OR NOT output MATCHES "on the box's and calibration points")
  message(FATAL_ERROR "export --calibrate-on ring: ${output}")
endif()
run_imin(1 export --model "${WORK_DIR}/policy.imn" --quantize int16 --calibrate-on nowhere --format imn
         --out "${WORK_DIR}/policy_nowhere.imn")
if(NOT output MATCHES "^imin: error: [^\n]*--calibrate-on nowhere: [^\n]+\n$" OR EXISTS "${WORK_DIR}/policy_nowhere.imn")
  message(FATAL_ERROR "export --calibrate-on a scenario that does not exist: ${output}")
endif()
run_imin(1 export --model "${WORK_DIR}/policy.imn" --quantize int8 --out "${WORK_DIR}/x.h")
file(WRITE "${WORK_DIR}/wrong_magic.imn" "XMN1")
run_imin(1 simulate --scenario ring --driver policy --model "${WORK_DIR}/wrong_magic.imn" --out "${WORK_DIR}/bad")
if(NOT output MATCHES "wrong_magic.imn: truncated: 4 bytes, expected at least 16 for the header")
  message(FATAL_ERROR "a damaged model: ${output}")
endif()
message(STATUS "ok: export (imn, c-header), policy run replayed identical, int8 and damaged models refused")
