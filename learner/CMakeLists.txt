# learner: training and evaluation (may allocate). Sees everything below it; nothing below sees it.
add_library(imin_learner STATIC
  src/elementary_functions.cpp
  src/special_functions.cpp
  src/quantizer.cpp
  src/metrics.cpp
  src/expert_data.cpp
  src/evaluation.cpp
  src/float_mlp.cpp
  src/distributions/beta_distribution.cpp
  src/nets/trainable_mlp.cpp
  src/optim/adam.cpp
  src/optim/conjugate_gradient.cpp
  src/distributions/beta_policy.cpp
  src/rl/advantage.cpp
  src/rl/rollout.cpp
  src/rl/trpo.cpp
  src/rl/training_checkpoint.cpp
  src/rl/trpo_trainer.cpp
  src/gail/discriminator.cpp
  src/gail/gail_trainer.cpp
  src/imitation/behavioural_cloning.cpp
  src/calibration/calibration.cpp
  src/interpolation/interpolation_set.cpp
  src/interpolation/indnet.cpp
  src/interpolation/imin_gail_trainer.cpp
  src/interpolation/gap_filling.cpp
  src/interpolation/interpolator_pretraining.cpp
)
add_library(imin::learner ALIAS imin_learner)
target_include_directories(imin_learner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(imin_learner PUBLIC imin::kernel Eigen3::Eigen Threads::Threads)
imin_target_defaults(imin_learner)
