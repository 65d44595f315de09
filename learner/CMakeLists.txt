# learner: training and evaluation (may allocate). Sees everything below it; nothing below sees it.
add_library(imin_learner STATIC
  src/data/expert_data.cpp
  src/data/expert_gaps.cpp
  src/data/gap_filling.cpp
  src/data/interpolation_set.cpp
  src/data/interpolator_pretraining.cpp
  src/distributions/beta_distribution.cpp
  src/distributions/beta_policy.cpp
  src/eval/evaluation.cpp
  src/eval/metrics.cpp
  src/eval/released_metrics.cpp
  src/export/quantization_check.cpp
  src/export/quantizer.cpp
  src/math/special_functions.cpp
  src/methods/adversarial_options.cpp
  src/methods/behavioural_cloning.cpp
  src/methods/gail_trainer.cpp
  src/methods/imin_gail_trainer.cpp
  src/methods/released_imin_gail.cpp
  src/methods/krauss_calibration.cpp
  src/methods/method.cpp
  src/methods/method_kinds.cpp
  src/nets/dense_products.cpp
  src/nets/discriminator.cpp
  src/nets/reconstruction_discriminator.cpp
  src/nets/float_mlp.cpp
  src/nets/gradient_penalty.cpp
  src/nets/indnet.cpp
  src/nets/trainable_mlp.cpp
  src/optim/adam.cpp
  src/optim/conjugate_gradient.cpp
  src/rl/advantage.cpp
  src/rl/reward_scale.cpp
  src/rl/rollout.cpp
  src/rl/trpo.cpp
  src/rl/trpo_trainer.cpp
  src/training/checkpoint.cpp
  src/training/runner.cpp
  src/training/train_log.cpp
)
# The dense products on SIMD lanes (learner/src/nets/dense_product_lanes.hpp), x86-64 only: each file gets its own
# instruction set, and dense_forward_product calls a file's kernel only on a processor that has it. No -mfma.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(imin_learner PRIVATE src/nets/dense_product_sse2.cpp src/nets/dense_product_avx2.cpp
                                      src/nets/dense_product_avx512.cpp)
  set_source_files_properties(src/nets/dense_product_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
  set_source_files_properties(src/nets/dense_product_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f")
endif()
# Adam's element-wise update vectorises its square root only without errno (sqrt is correctly rounded either way).
set_source_files_properties(src/optim/adam.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
add_library(imin::learner ALIAS imin_learner)
target_include_directories(imin_learner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(imin_learner PUBLIC imin::kernel Eigen3::Eigen Threads::Threads)
imin_target_defaults(imin_learner)
