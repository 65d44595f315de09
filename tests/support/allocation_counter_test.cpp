// Tests for the allocation counter and guard: every allocation path is counted, the guard fails a test that
// allocates (the negative control) and passes one that does not.
#include "support/allocation_counter.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <memory>
#include <vector>

namespace {

// Keeps the optimiser from removing an allocation whose result is otherwise unused.
void keep(void* pointer) { asm volatile("" : : "g"(pointer) : "memory"); }

TEST(AllocationCounter, CountsEveryAllocationPath) {
  imin_test::AllocationCounter counter;
  void* a = std::malloc(16);
  keep(a);
  void* b = std::calloc(4, 8);
  keep(b);
  a = std::realloc(a, 4096);
  keep(a);
  void* c = std::aligned_alloc(64, 128);
  keep(c);
  auto d = std::make_unique<int[]>(10);
  keep(d.get());
  auto e = std::make_unique<double>(1.0);
  keep(e.get());
  Eigen::MatrixXd f(20, 20);
  keep(f.data());
  EXPECT_EQ(counter.count(), 7u);
  std::free(a);
  std::free(b);
  std::free(c);
}

TEST(AllocationCounter, FreeingIsNotCounted) {
  void* pointer = std::malloc(8);
  keep(pointer);
  imin_test::AllocationCounter counter;
  std::free(pointer);
  EXPECT_EQ(counter.count(), 0u);
}

TEST(AllocationGuard, PassesCodeThatDoesNotAllocate) {
  Eigen::Matrix<double, 4, 4> fixed = Eigen::Matrix<double, 4, 4>::Identity();
  std::vector<double> buffer(64, 1.0);
  imin_test::AllocationGuard guard("fixed-size arithmetic");
  Eigen::Matrix<double, 4, 4> product;
  product.noalias() = fixed * fixed;
  double sum = 0.0;
  for (double value : buffer) sum += value;
  EXPECT_EQ(sum + product.trace(), 68.0);
}

// The negative control: an allocation inside the guard must fail the test, and the failure must name the scope.
TEST(AllocationGuard, CatchesAnAllocation) {
  EXPECT_NONFATAL_FAILURE(
      {
        imin_test::AllocationGuard guard("deliberately allocating scope");
        std::vector<int> grows;
        grows.push_back(1);
        keep(grows.data());
      },
      "deliberately allocating scope: 1 allocation(s) where none are allowed");
}

}  // namespace
