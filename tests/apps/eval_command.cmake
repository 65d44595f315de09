# `imin eval` end to end: a policy scores 0 against its own run and more against the IDM expert; --json prints the
# fields; a missing expert file and an expert of another scenario are refused by name.
# Usage: cmake -DIMIN=... -DMAKE_POLICY=... -DWORK_DIR=... -P eval_command.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include(${CMAKE_CURRENT_LIST_DIR}/run_imin.cmake)
execute_process(COMMAND ${MAKE_POLICY} "${WORK_DIR}/policy.imn" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "make_test_policy failed")
endif()
run_imin(0 simulate --scenario ring --driver idm --idm-spread 0.1 --duration 60 --out "${WORK_DIR}/expert")
run_imin(0 simulate --scenario ring --driver policy --model "${WORK_DIR}/policy.imn" --duration 60 --out "${WORK_DIR}/self")
run_imin(0 eval --model "${WORK_DIR}/policy.imn" --scenario ring --expert "${WORK_DIR}/self" --json)
if(NOT output MATCHES "\"rmse_pos_km\":0\\.0," OR NOT output MATCHES "\"rmse_time_s\":0\\.0," OR
   NOT output MATCHES "\"timed_vehicles\":22")
  message(FATAL_ERROR "a policy against its own run: ${output}")
endif()
run_imin(0 eval --model "${WORK_DIR}/policy.imn" --scenario ring --expert "${WORK_DIR}/expert")
if(NOT output MATCHES "rmse_time_s [0-9.]+ \\(22 vehicles, first lap\\)\nrmse_pos_km 0\\.[0-9]*[1-9]")
  message(FATAL_ERROR "a policy against the IDM expert: ${output}")
endif()
run_imin(1 eval --model "${WORK_DIR}/policy.imn" --scenario ring --expert "${WORK_DIR}/nowhere")
if(NOT output MATCHES "nowhere/dense.csv: cannot read")
  message(FATAL_ERROR "a missing expert: ${output}")
endif()
run_imin(1 eval --model "${WORK_DIR}/policy.imn" --scenario intersection --expert "${WORK_DIR}/expert")
if(NOT output MATCHES "expert/dense.csv: row 2, column vehicle_id: 'placed_0' is not a vehicle the scenario spawns")
  message(FATAL_ERROR "an expert of another scenario: ${output}")
endif()
# A model trained with the policy stop lines (its train.log says so), driven without them, gets one note on
# stderr, in eval and in simulate; driven with them, none.
run_imin(0 simulate --scenario intersection --driver cityflow --duration 40 --out "${WORK_DIR}/x_expert")
run_imin(0 train --method gail --scenario intersection --expert "${WORK_DIR}/x_expert" --iterations 1
         --policy-stop-lines --out "${WORK_DIR}/x.imn")
set(note "note: [^
]*x.imn was trained with --policy-stop-lines \\([^
]*x.imn.train.log\\); this run is without it
")
expect_imin(0 "${note}" eval --model "${WORK_DIR}/x.imn" --scenario intersection --expert "${WORK_DIR}/x_expert")
expect_imin(0 "${note}" simulate --scenario intersection --driver policy --model "${WORK_DIR}/x.imn" --duration 5
            --out "${WORK_DIR}/x_run")
run_imin(0 eval --model "${WORK_DIR}/x.imn" --scenario intersection --expert "${WORK_DIR}/x_expert"
         --policy-stop-lines)
if(output MATCHES "note:")
  message(FATAL_ERROR "a model driven under its own training's rule: ${output}")
endif()
# The paper's test cap (--cityflow-cap) is part of the run: run.log records it (only when set) and the
# replay repeats it; a run without it records nothing of it.
run_imin(0 simulate --scenario intersection --driver policy --model "${WORK_DIR}/x.imn" --duration 20
         --policy-stop-lines --cityflow-cap --out "${WORK_DIR}/x_capped")
file(READ "${WORK_DIR}/x_capped/run.log" capped_log)
file(READ "${WORK_DIR}/x_run/run.log" free_log)
if(NOT capped_log MATCHES "\ncityflow_cap yes\n" OR free_log MATCHES "cityflow_cap")
  message(FATAL_ERROR "run.log and the cap: ${capped_log}")
endif()
expect_imin(0 "^identical: 20 steps" replay "${WORK_DIR}/x_capped/run.log")
# Teacher forcing (--policy-teacher-forced): the policy's run is the cityflow driver's, to the state hash.
run_imin(0 simulate --scenario intersection --driver policy --model "${WORK_DIR}/x.imn" --duration 20
         --policy-teacher-forced --out "${WORK_DIR}/x_forced")
run_imin(0 simulate --scenario intersection --driver cityflow --duration 20 --out "${WORK_DIR}/x_cityflow")
file(READ "${WORK_DIR}/x_forced/summary.json" forced_summary)
file(READ "${WORK_DIR}/x_cityflow/summary.json" cityflow_summary)
string(JSON forced_hash GET "${forced_summary}" state_hash)
string(JSON cityflow_hash GET "${cityflow_summary}" state_hash)
file(READ "${WORK_DIR}/x_forced/run.log" forced_log)
if(NOT forced_hash STREQUAL cityflow_hash OR NOT forced_log MATCHES "\npolicy_teacher_forced yes\n")
  message(FATAL_ERROR "teacher forcing: ${forced_hash} against cityflow's ${cityflow_hash}")
endif()
# The oracle: the expert's own driver model re-simulated scores 0; --tracks writes every expert, sighted and
# generated point; --model or --driver, one of them.
run_imin(0 eval --driver idm --idm-spread 0.1 --scenario ring --expert "${WORK_DIR}/expert" --json
         --tracks "${WORK_DIR}/tracks.csv")
if(NOT output MATCHES "\"rmse_pos_km\":0\\.0," OR NOT output MATCHES "\"rmse_time_s\":0\\.0,")
  message(FATAL_ERROR "the oracle against its own expert: ${output}")
endif()
file(STRINGS "${WORK_DIR}/tracks.csv" rows)
list(GET rows 0 header)
list(FILTER rows INCLUDE REGEX "^(expert|observed|generated),placed_0,")
if(NOT header STREQUAL "source,vehicle_id,t_s,route_m,speed_mps" OR NOT rows)
  message(FATAL_ERROR "tracks.csv: ${header}")
endif()
run_imin(0 eval --driver idm --scenario ring --expert "${WORK_DIR}/expert" --json)
if(output MATCHES "\"rmse_pos_km\":0\\.0,")
  message(FATAL_ERROR "an IDM without the expert's spread scores 0: ${output}")
endif()
expect_imin(1 "^imin: error: eval: expected --model, --driver or --top-speed\n$" eval --scenario ring --expert "${WORK_DIR}/expert")
expect_imin(2 "excludes" eval --model "${WORK_DIR}/policy.imn" --driver idm --scenario ring --expert "${WORK_DIR}/expert")
message(STATUS "ok: eval scores a policy against itself 0 and against the expert more; bad experts refused")
# The paper's protocol (issue 28): under --protocol paper (the cap, a Beta draw, the released metrics) the sanity
# policy asking for top speed everywhere is the cityflow expert exactly over the expert's 300 s ... and over the
# released default episode of 500 s only its travel times of the vehicles the expert's recording cut differ;
# without the cap it is far off. The JSON says which protocol, metrics and action made it.
run_imin(0 simulate --scenario intersection --driver cityflow --duration 120 --out "${WORK_DIR}/p_expert")
run_imin(0 eval --top-speed --scenario intersection --expert "${WORK_DIR}/p_expert" --protocol paper --episode 120
         --json)
if(NOT output MATCHES "\"rmse_pos_km\":0\\.0," OR NOT output MATCHES "\"rmse_time_s\":0\\.0," OR
   NOT output MATCHES "\"rmse_time_sparse_s\":0\\.0," OR NOT output MATCHES "\"protocol\":\"paper\"" OR
   NOT output MATCHES "\"metrics\":\"released\"" OR NOT output MATCHES "\"action\":\"sample\"" OR
   NOT output MATCHES "\"cityflow_cap\":true")
  message(FATAL_ERROR "the top-speed policy under the cap: ${output}")
endif()
run_imin(0 eval --top-speed --scenario intersection --expert "${WORK_DIR}/p_expert" --protocol paper --json)
string(JSON released_time GET "${output}" rmse_time_s)
string(JSON strict_time GET "${output}" strict rmse_time_s)
if(NOT output MATCHES "\"rmse_pos_km\":0\\.0," OR NOT released_time GREATER 1 OR NOT strict_time EQUAL 0 OR
   NOT output MATCHES "\"episode_s\":500")
  message(FATAL_ERROR "the top-speed policy over the released 500 s: ${output}")
endif()
run_imin(0 eval --top-speed --scenario intersection --expert "${WORK_DIR}/p_expert" --metrics released --episode 120
         --json)
if(output MATCHES "\"rmse_pos_km\":0\\.0," OR NOT output MATCHES "\"cityflow_cap\":false")
  message(FATAL_ERROR "the top-speed policy without the cap: ${output}")
endif()
# The paper's training (train --protocol paper): teacher forced, gamma 0, D once then frozen, an update per 50 s
# window after a whole first episode, --iterations counting episodes (2 episodes of 120 s: 1 + 2 windows), each
# episode's last checkpoint tested as released; ImIn-GAIL as the released variant. train.log records all of it.
run_imin(0 train --method gail --scenario intersection --expert "${WORK_DIR}/p_expert" --protocol paper --iterations 2
         --curve-every 1 --out "${WORK_DIR}/p_gail.imn")
file(READ "${WORK_DIR}/p_gail.imn.train.log" log)
foreach(line "protocol paper" "policy_teacher_forced yes" "gamma 0" "discriminator-rounds 1" "discriminator-steps 500"
             "update-window 50" "iterations 3")
  if(NOT log MATCHES "\n${line}\n")
    message(FATAL_ERROR "train --protocol paper: train.log lacks '${line}': ${log}")
  endif()
endforeach()
string(REGEX MATCHALL "\niteration [0-9]+ [^\n]*curve_rmse_pos_km" curves "${log}")
list(LENGTH curves curve_count)
if(NOT curve_count EQUAL 2 OR NOT log MATCHES "\niteration 1 [^\n]*kl 0 ")
  message(FATAL_ERROR "train --protocol paper: ${curve_count} curve points (expected the two episodes' ends), or an update in episode 0: ${log}")
endif()
# Each element can be taken out: --policy-teacher-forced=false lets the policy drive in the paper's training.
run_imin(0 train --method gail --scenario intersection --expert "${WORK_DIR}/p_expert" --protocol paper --iterations 2
         --policy-teacher-forced=false --out "${WORK_DIR}/p_free.imn")
file(READ "${WORK_DIR}/p_free.imn.train.log" log)
if(log MATCHES "policy_teacher_forced" OR NOT log MATCHES "\nprotocol paper\n")
  message(FATAL_ERROR "train --protocol paper --policy-teacher-forced=false: ${log}")
endif()
run_imin(0 train --method imin-gail --scenario intersection --expert "${WORK_DIR}/p_expert" --protocol paper
         --iterations 2 --out "${WORK_DIR}/p_imin.imn")
file(READ "${WORK_DIR}/p_imin.imn.train.log" log)
if(NOT log MATCHES "\nreleased-variant 1\n" OR NOT log MATCHES "\nindnet-rounds 1\n")
  message(FATAL_ERROR "train --protocol paper, imin-gail: ${log}")
endif()
# The strict protocol's output is unchanged by it: no protocol fields.
run_imin(0 eval --model "${WORK_DIR}/policy.imn" --scenario ring --expert "${WORK_DIR}/self" --json)
if(output MATCHES "protocol")
  message(FATAL_ERROR "the strict protocol's JSON: ${output}")
endif()
