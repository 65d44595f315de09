#include "learner/methods/method.hpp"

#include "hal/fatal.hpp"

namespace learner {

double MethodSettings::number(const std::string& name) const {
  for (const auto& [key, value] : values) {
    if (key == name) return value;
  }
  hal::fatal(__FILE__, __LINE__, "a method read an option its row of the method-kind table does not declare");
}

bool Method::finite() const {
  const TrainableMlp* p = policy();
  return p == nullptr || p->parameters().allFinite();
}

}  // namespace learner
