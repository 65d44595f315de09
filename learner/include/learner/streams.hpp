// Every random stream of the learner, named and frozen. A stream is a kernel::random::RandomStream keyed by
// (seed, stream id, counter); the ids below are part of every trained model's bytes (TrpoTrainer's golden weight
// hash, the committed results), so none may change and none may be reused: a new purpose takes a new id.
// Most ids spell their purpose in ASCII with a counter in the last byte ("policy", 1); the first methods' ids are
// the small numbers they were born with and keep them.
#pragma once

#include <cstdint>

namespace learner::streams {

// TRPO (rl/trpo_trainer.cpp), under the training seed: the networks' initial weights, the rollouts' seeds and the
// value function's minibatch order.
inline constexpr std::uint64_t kPolicyInit = 0x7470'6f6c'6963'7901ull;    // "tpolicy", 1
inline constexpr std::uint64_t kValueInit = 0x7476'616c'7565'0002ull;     // "tvalue", 2
inline constexpr std::uint64_t kRolloutSeeds = 0x7472'6f6c'6c6f'0003ull;  // "trollo", 3
inline constexpr std::uint64_t kValueShuffle = 0x7473'6875'6666'0004ull;  // "tshuff", 4

// GAIL's discriminator (methods/gail_trainer.cpp): its initial weights and its minibatch order.
inline constexpr std::uint64_t kDiscriminatorInit = 0x7464'6973'6372'0005ull;     // "tdiscr", 5
inline constexpr std::uint64_t kDiscriminatorShuffle = 0x7464'6973'6372'0006ull;  // "tdiscr", 6

// The adversarial methods' behavioural-cloning warm start (methods/adversarial_options.cpp): its minibatch order.
inline constexpr std::uint64_t kWarmStartShuffle = 0x7477'6172'6d73'0007ull;  // "twarms", 7

// InDNet (nets/indnet.cpp, methods/imin_gail_trainer.cpp, data/interpolator_pretraining.cpp): the interpolator's
// and the discriminator module's initial weights, ImIn-GAIL's minibatch order and the pretraining's.
inline constexpr std::uint64_t kInterpolatorInit = 0x696e'646e'6574'0001ull;         // "indnet", 1
inline constexpr std::uint64_t kInDNetDiscriminatorInit = 0x696e'646e'6574'0002ull;  // "indnet", 2
inline constexpr std::uint64_t kInDNetShuffle = 0x696e'646e'6574'0003ull;            // "indnet", 3
inline constexpr std::uint64_t kPretrainingShuffle = 0x696e'646e'6574'0004ull;       // "indnet", 4

// The paper's released ImIn-GAIL discriminator (nets/reconstruction_discriminator.cpp): its reconstruction
// network's and its discriminator's initial weights, and its minibatch order.
inline constexpr std::uint64_t kReconstructionInit = 0x7265'6c65'6173'0001ull;               // "releas", 1
inline constexpr std::uint64_t kReconstructionDiscriminatorInit = 0x7265'6c65'6173'0002ull;  // "releas", 2
inline constexpr std::uint64_t kReconstructionShuffle = 0x7265'6c65'6173'0003ull;            // "releas", 3

// Behavioural cloning (methods/behavioural_cloning.cpp): the policy's initial weights and the minibatch order.
inline constexpr std::uint64_t kBcPolicyInit = 1;
inline constexpr std::uint64_t kBcShuffle = 2;

// The Krauss calibrations (methods/krauss_calibration.cpp): random search's draws, and the one draw that seeds
// the calibration runs' dawdling (their spawns stay the scenario seed's).
inline constexpr std::uint64_t kCalibrationDraws = 3;
inline constexpr std::uint64_t kCalibrationRunSeed = 4;

// The quantizer's acceptance check (export/quantization_check.cpp), under the fixed seed kExportSeed ("export"):
// the points of the policy's feature box and of the interpolator's input box; and, independent of those, the
// points the quantizer chooses its formats from (so that the check measures points the formats never saw).
inline constexpr std::uint64_t kExportSeed = 0x6578706f7274ull;
inline constexpr std::uint64_t kFeatureBoxPoints = 1;
inline constexpr std::uint64_t kInterpolatorBoxPoints = 2;
inline constexpr std::uint64_t kFeatureBoxCalibration = 3;
inline constexpr std::uint64_t kInterpolatorBoxCalibration = 4;
inline constexpr std::uint64_t kOtherBoxCalibration = 5;

}  // namespace learner::streams
