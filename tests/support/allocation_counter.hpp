// Allocation counting for tests: every malloc, calloc, realloc, aligned allocation and operator new of the process
// is counted, so a test can prove that a piece of code allocates nothing.
#pragma once

#include <cstdint>

namespace imin_test {

// Total allocations made by the process since it started (all threads); free and delete are not counted.
std::uint64_t allocations_so_far();

// Counts the allocations made between its construction and a call to count().
class AllocationCounter {
 public:
  AllocationCounter() : start_(allocations_so_far()) {}
  // Allocations since construction.
  std::uint64_t count() const { return allocations_so_far() - start_; }

 private:
  std::uint64_t start_;
};

// Fails the current test (non-fatally, naming `what`) if anything allocates during its lifetime; it also switches
// off Eigen's run-time malloc permission (EIGEN_RUNTIME_NO_MALLOC) for the same scope, where Eigen asserts are on.
class AllocationGuard {
 public:
  explicit AllocationGuard(const char* what);
  ~AllocationGuard();
  AllocationGuard(const AllocationGuard&) = delete;
  AllocationGuard& operator=(const AllocationGuard&) = delete;

 private:
  const char* what_;
  AllocationCounter counter_;
};

}  // namespace imin_test
