// Tests for the allocation counter and guard: every allocation path is counted, the guard fails a test that
// allocates (the negative control) and passes one that does not.
#include "support/allocation_counter.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <malloc.h>

#include <Eigen/Core>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <new>
#include <string>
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

// Each allocation path on its own: exactly one counted allocation, whatever the size and alignment.
TEST(AllocationCounter, CountsEachAllocationPathOnce) {
  struct Path {
    const char* name;
    std::function<void()> allocate_and_free;
  };
  const std::vector<Path> paths = {
      {"malloc", [] { void* p = std::malloc(24); keep(p); std::free(p); }},
      {"calloc", [] { void* p = std::calloc(3, 8); keep(p); std::free(p); }},
      {"realloc of null", [] { void* p = std::realloc(nullptr, 40); keep(p); std::free(p); }},
      {"aligned_alloc", [] { void* p = std::aligned_alloc(64, 128); keep(p); std::free(p); }},
      {"posix_memalign", [] { void* p = nullptr; EXPECT_EQ(posix_memalign(&p, 32, 96), 0); keep(p); std::free(p); }},
      {"memalign", [] { void* p = memalign(128, 256); keep(p); std::free(p); }},
      {"valloc", [] { void* p = valloc(100); keep(p); std::free(p); }},
      {"pvalloc", [] { void* p = pvalloc(100); keep(p); std::free(p); }},
      {"strdup", [] { char* p = strdup("imin"); keep(p); std::free(p); }},
      {"new", [] { int* p = new int(3); keep(p); delete p; }},
      {"new[]", [] { int* p = new int[7]; keep(p); delete[] p; }},
      {"nothrow new", [] { int* p = new (std::nothrow) int(3); keep(p); delete p; }},
      {"nothrow new[]", [] { int* p = new (std::nothrow) int[7]; keep(p); delete[] p; }},
      {"aligned new", [] { struct alignas(64) Wide { char c[64]; }; Wide* p = new Wide; keep(p); delete p; }},
      {"aligned new[]", [] { struct alignas(64) Wide { char c[64]; }; Wide* p = new Wide[3]; keep(p); delete[] p; }},
      {"nothrow aligned new", [] { void* p = ::operator new(48, std::align_val_t{64}, std::nothrow); keep(p);
                                   ::operator delete(p, std::align_val_t{64}); }},
      {"nothrow aligned new[]", [] { void* p = ::operator new[](48, std::align_val_t{64}, std::nothrow); keep(p);
                                     ::operator delete[](p, std::align_val_t{64}); }},
      {"std::string beyond its small buffer", [] { std::string s(100, 'x'); keep(s.data()); }},
  };
  for (const Path& path : paths) {
    imin_test::AllocationCounter counter;
    path.allocate_and_free();
    EXPECT_EQ(counter.count(), 1u) << path.name;
  }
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
