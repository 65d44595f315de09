# `imin train --method imin-gail`, `imin interpolate` and the two-step variants end to end on the ring: ImIn-GAIL
# writes a policy and an interpolator, the same seed the same bytes and another seed others, a resumed run the bytes
# of the uninterrupted one; its ablation flags are recorded and change the result; every interpolation method fills
# the expert's gaps and is scored against its dense.csv, the trained interpolator also as int16; the two-step
# variants train on filled experts; experts with one point per vehicle, or with vehicles missing, train with a
# warning; bad arguments are refused in one line.
# Usage: cmake -DIMIN=... -DWORK_DIR=... -P imin_gail_command.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include(${CMAKE_CURRENT_LIST_DIR}/run_imin.cmake)
set(w "${WORK_DIR}")
run_imin(0 simulate --scenario ring --driver idm --idm-spread 0.1 --duration 40 --out "${w}/expert")
set(imin_gail train --method imin-gail --scenario ring)
set(train ${imin_gail} --expert "${w}/expert")
expect_imin(0 "iteration 2/2  return [-0-9.]+  reward [-0-9.]+  d_expert_accuracy [0-9.]+  d_generated_accuracy [0-9.]+  kl .*  d_interpolated_accuracy [0-9.]+  d_observed_accuracy [0-9.]+  indnet_loss [0-9.]+  indnet_interpolation_loss [0-9.]+  indnet_discrimination_loss [0-9.]+  interpolation_rmse_before [0-9.]+  interpolation_rmse_after [0-9.]+  interpolation_speed_rmse_mps [0-9.]+  examples [1-9][0-9]*"
  ${train} --seed 1 --iterations 2 --out "${w}/a.imn")
if(NOT output MATCHES "wrote .*/a.imn and .*/a.interpolator.imn")
  message(FATAL_ERROR "imin-gail's outputs: ${output}")
endif()
file(READ "${w}/a.imn.train.log" log)
if(NOT log MATCHES "method imin-gail\n" OR
   NOT log MATCHES "\ncameras points:0,57.5,115,172.5\nexpert_points [1-9][0-9]*\nrollouts 1\nlambda 0.5\ngap-input 0\nno-observed-expert 0\nobserved-share pooled\nstop-discrimination-gradient 0\nindnet-epochs 10\nindnet-lr 1e-04\n" OR
   NOT log MATCHES "\nfact expert_gap_points [1-9][0-9]*\nfact expert_vehicles 22\nfact expert_vehicles_without_gaps 0\n")
  message(FATAL_ERROR "imin-gail's train.log: ${log}")
endif()
run_imin(0 ${train} --seed 1 --iterations 2 --out "${w}/b.imn")
run_imin(0 ${train} --seed 2 --iterations 2 --out "${w}/c.imn")
run_imin(0 ${train} --seed 1 --iterations 1 --out "${w}/r.imn")
run_imin(0 ${train} --seed 1 --iterations 2 --resume --out "${w}/r.imn")
foreach(x a b c r)
  file(SHA256 "${w}/${x}.imn" h${x})
  file(SHA256 "${w}/${x}.interpolator.imn" i${x})
endforeach()
if(NOT ha STREQUAL hb OR ha STREQUAL hc OR NOT ha STREQUAL hr OR NOT ia STREQUAL ib OR ia STREQUAL ic OR NOT ia STREQUAL ir)
  message(FATAL_ERROR "imin-gail: same seed ${ha} ${hb}, other seed ${hc}, resumed ${hr}; interpolators ${ia} ${ib} ${ic} ${ir}")
endif()
file(READ "${w}/r.imn.train.log" rlog)
if(NOT rlog MATCHES "\nresumed 1\n")
  message(FATAL_ERROR "the resume in train.log: ${rlog}")
endif()
# Each ablation flag is recorded and changes the interpolator.
foreach(flags "--lambda;0.2" "--gap-input" "--observed-share;0.5" "--no-observed-expert" "--stop-discrimination-gradient" "--indnet-epochs;3"
              "--indnet-lr;0.001")
  string(MAKE_C_IDENTIFIER "${flags}" name)
  run_imin(0 ${train} --seed 1 --iterations 2 ${flags} --out "${w}/${name}.imn")
  file(SHA256 "${w}/${name}.interpolator.imn" h)
  if(h STREQUAL ia)
    message(FATAL_ERROR "${flags} wrote the default run's interpolator")
  endif()
endforeach()
file(READ "${w}/__lambda_0_2.imn.train.log" l1)
file(READ "${w}/__gap_input.imn.train.log" l2)
file(READ "${w}/__no_observed_expert.imn.train.log" l3)
file(READ "${w}/__stop_discrimination_gradient.imn.train.log" l4)
file(READ "${w}/__observed_share_0_5.imn.train.log" l5)
if(NOT l1 MATCHES "\nlambda 0.2\n" OR NOT l2 MATCHES "\ngap-input 1\n" OR NOT l3 MATCHES "\nno-observed-expert 1\n" OR
   NOT l4 MATCHES "\nstop-discrimination-gradient 1\n" OR NOT l5 MATCHES "\nobserved-share 0.5\n")
  message(FATAL_ERROR "the ablation flags in train.log")
endif()
# A GAIL checkpoint is not an ImIn-GAIL one.
run_imin(0 train --method gail --scenario ring --expert "${w}/expert" --seed 1 --iterations 1 --out "${w}/g.imn")
file(COPY_FILE "${w}/g.imn.ckpt" "${w}/x.imn.ckpt")
expect_imin(1 "x.imn.ckpt: the checkpoint is from gail training, not imin-gail\n$"
  ${train} --seed 1 --iterations 2 --resume --out "${w}/x.imn")
# The policy is a policy like any other: evaluated and exported.
expect_imin(0 "\"rmse_pos_km\":[0-9.e-]+"
  eval --model "${w}/a.imn" --scenario ring --expert "${w}/expert" --json)

# Every interpolation method, scored against the expert's dense.csv.
foreach(method linear pchip kalman)
  run_imin(0 interpolate --method ${method} --scenario ring --expert "${w}/expert" --out "${w}/${method}.csv" --json)
  if(NOT output MATCHES "\"filled_points\":[1-9][0-9]*" OR NOT output MATCHES "\"rmse_position_m\":[0-9.e-]+" OR
     NOT output MATCHES "\"vehicles_without_gaps\":0")
    message(FATAL_ERROR "interpolate ${method}: ${output}")
  endif()
  file(STRINGS "${w}/${method}.csv" rows LIMIT_COUNT 2)
  list(GET rows 0 header)
  list(GET rows 1 first)
  if(NOT header STREQUAL "vehicle_id,t_s,route_m,speed_mps,observed" OR NOT first MATCHES "^placed_0,0,[0-9.e+-]+,[0-9.e+-]+,1$")
    message(FATAL_ERROR "interpolate ${method}'s CSV: ${rows}")
  endif()
endforeach()
expect_imin(0 "against .*dense.csv at [1-9][0-9]* filled points: rmse position [0-9.]+ m, speed [0-9.]+ m/s"
  interpolate --method indnet --model "${w}/a.interpolator.imn" --scenario ring --expert "${w}/expert"
         --out "${w}/indnet.csv")
# The interpolator exports to int16 (its outputs checked against float32), runs as int16 and exports as a C header.
expect_imin(0 "output error of int16 against float32 over 2000 interpolator inputs: worst [0-9.e-]+"
  export --model "${w}/a.interpolator.imn" --quantize int16 --format imn --out "${w}/a_q16.interpolator.imn")
run_imin(0 interpolate --method indnet --model "${w}/a_q16.interpolator.imn" --scenario ring --expert "${w}/expert"
         --out "${w}/indnet_q16.csv")
run_imin(0 export --model "${w}/a.interpolator.imn" --format c-header --prefix roadside_interpolator --out "${w}/i.h")
file(READ "${w}/i.h" header)
if(NOT header MATCHES "roadside_interpolator")
  message(FATAL_ERROR "the interpolator's C header")
endif()
expect_imin(1 "--method indnet: expected --model with a trained interpolator \\(.imn\\)\n$"
  interpolate --method indnet --scenario ring --expert "${w}/expert" --out "${w}/x.csv")
expect_imin(1 "a.imn: the network takes 11 inputs; an interpolator takes 25 or 26; expected an interpolator"
  interpolate --method indnet --model "${w}/a.imn" --scenario ring --expert "${w}/expert" --out "${w}/x.csv")
expect_imin(1 "--method spline: expected linear, pchip, kalman or indnet\n$"
  interpolate --method spline --scenario ring --expert "${w}/expert" --out "${w}/x.csv")

# The two-step variants.
run_imin(0 train --method bc --two-step linear --scenario ring --expert "${w}/expert" --seed 1 --iterations 2
         --out "${w}/bc_linear.imn")
run_imin(0 train --method bc --two-step interpolator --interpolator-epochs 2 --scenario ring --expert "${w}/expert"
         --seed 1 --iterations 2 --out "${w}/bc_interp.imn")
file(READ "${w}/bc_interp.imn.train.log" tlog)
if(NOT tlog MATCHES "\ntwo_step interpolator\npretraining_cameras points:0,57.5,115,172.5\npretraining_epochs 2\npretraining_lr 0.001\n" OR
   NOT tlog MATCHES "\nfilled_points [1-9][0-9]*\n" OR NOT tlog MATCHES "\nfact pretraining_examples [1-9][0-9]*\n" OR
   NOT EXISTS "${w}/bc_interp.interpolator.imn")
  message(FATAL_ERROR "the two-step interpolator's train.log: ${tlog}")
endif()
run_imin(0 train --method cfm-rs --two-step interpolator --interpolator "${w}/a.interpolator.imn" --scenario ring
         --expert "${w}/expert" --seed 1 --iterations 2 --out "${w}/rs_interp.json")
run_imin(0 train --method gail --two-step linear --scenario ring --expert "${w}/expert" --seed 1 --iterations 1
         --out "${w}/gail_linear.imn")
file(SHA256 "${w}/bc_linear.imn" l)
file(SHA256 "${w}/bc_interp.imn" i)
if(l STREQUAL i)
  message(FATAL_ERROR "the linear and interpolator two-step variants trained the same BC policy")
endif()
# ImIn-GAIL can start from a pretrained interpolator; a policy is not one.
run_imin(0 ${train} --seed 1 --iterations 1 --interpolator "${w}/bc_interp.interpolator.imn" --out "${w}/started.imn")
file(READ "${w}/started.imn.train.log" slog)
if(NOT slog MATCHES "\ninterpolator_start .*bc_interp.interpolator.imn [0-9a-f]+\n")
  message(FATAL_ERROR "imin-gail from a pretrained interpolator: ${slog}")
endif()
expect_imin(1 "a.imn: the given interpolator takes 11 inputs; this run's are 25\n$"
  ${train} --seed 1 --iterations 1 --interpolator "${w}/a.imn" --out "${w}/x.imn")
expect_imin(1 "--two-step: imin-gail does not train on a filled expert; expected one of cfm-rs, cfm-ts, bc, gail\n$"
  train --method imin-gail --two-step linear --scenario ring --expert "${w}/expert" --out "${w}/x.imn")
expect_imin(1 "--two-step cubic: expected interpolator or linear\n$"
  train --method bc --two-step cubic --scenario ring --expert "${w}/expert" --out "${w}/x.imn")

# One sighting per vehicle, all at one time (no cameras: each vehicle is seen as it starts), and an expert that
# lacks most vehicles: ImIn-GAIL trains and warns.
run_imin(0 simulate --scenario ring --driver idm --idm-spread 0.1 --duration 40 --cameras none --out "${w}/once")
run_imin(0 ${imin_gail} --expert "${w}/once" --seed 1 --iterations 1 --out "${w}/once.imn")
if(NOT output MATCHES "warning: .*once/sparse.csv: 22 of 22 vehicles have a single point or sightings on consecutive steps only" OR
   NOT output MATCHES "wrote ")
  message(FATAL_ERROR "a sparse expert of single points: ${output}")
endif()
file(MAKE_DIRECTORY "${w}/few")
file(STRINGS "${w}/expert/sparse.csv" sparse_rows)
list(GET sparse_rows 0 header)
set(few "${header}\n")
foreach(row IN LISTS sparse_rows)
  if(row MATCHES "^placed_(0|1|2),")
    string(APPEND few "${row}\n")
  endif()
endforeach()
file(WRITE "${w}/few/sparse.csv" "${few}")
expect_imin(0 "wrote "
  ${imin_gail} --expert "${w}/few" --seed 1 --iterations 1 --out "${w}/few.imn")
file(READ "${w}/few.imn.train.log" flog)
if(NOT flog MATCHES "\nfact expert_vehicles 3\n")
  message(FATAL_ERROR "an expert of three vehicles in train.log: ${flog}")
endif()
run_imin(0 interpolate --method pchip --scenario ring --expert "${w}/once" --out "${w}/once.csv")
if(NOT output MATCHES "warning: .*22 of 22 vehicles" OR NOT output MATCHES "0 filled points")
  message(FATAL_ERROR "interpolating single points: ${output}")
endif()
# The sparsity study's sampler: an expert seen by rate:0.2 cameras, and rollouts downsampled by the same rule.
run_imin(0 simulate --scenario ring --driver idm --idm-spread 0.1 --duration 40 --cameras rate:0.2 --out "${w}/rate")
run_imin(0 ${imin_gail} --expert "${w}/rate" --cameras rate:0.2 --seed 1 --iterations 1 --out "${w}/rate.imn")
file(READ "${w}/rate.imn.train.log" ratelog)
if(NOT ratelog MATCHES "\ncameras rate:0.2\n" OR NOT ratelog MATCHES "\nfact expert_gap_points [1-9][0-9]*\n" OR
   NOT ratelog MATCHES " examples [1-9][0-9]*\n")
  message(FATAL_ERROR "imin-gail with rate:0.2 cameras: ${ratelog}")
endif()
message(STATUS "ok: imin-gail deterministic per seed, resume exact, ablations recorded; every interpolator scored; two-step variants train")
