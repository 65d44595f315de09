#include "drivers/drivers.hpp"

namespace kernel {

const Driver& driver_for(DriverKind kind) {
  switch (kind) {
    case DriverKind::cityflow: return cityflow_driver();
    case DriverKind::krauss: return krauss_driver();
    case DriverKind::krauss1998: return krauss1998_driver();
    case DriverKind::idm: return idm_driver();
    case DriverKind::replay: return replay_driver();
    case DriverKind::policy: return policy_driver();
  }
  return cityflow_driver();
}

}  // namespace kernel
