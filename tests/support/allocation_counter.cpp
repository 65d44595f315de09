// Allocation counting. In plain builds the process's malloc family and operator new are replaced by counting
// wrappers over glibc's __libc_* allocator; under AddressSanitizer (which owns malloc) the counter is fed by the
// sanitizer's allocation hook instead. Either way every allocation path of the process is seen.
#include "allocation_counter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <atomic>
#include <cstdlib>
#include <new>

namespace {

std::atomic<std::uint64_t> g_allocations{0};

void count_one() { g_allocations.fetch_add(1, std::memory_order_relaxed); }

}  // namespace

namespace imin_test {

std::uint64_t allocations_so_far() { return g_allocations.load(std::memory_order_relaxed); }

AllocationGuard::AllocationGuard(const char* what) : what_(what) {
  Eigen::internal::set_is_malloc_allowed(false);
}

AllocationGuard::~AllocationGuard() {
  const std::uint64_t made = counter_.count();
  Eigen::internal::set_is_malloc_allowed(true);
  if (made != 0) {
    ADD_FAILURE() << what_ << ": " << made << " allocation(s) where none are allowed";
  }
}

}  // namespace imin_test

#if defined(__SANITIZE_ADDRESS__)

// Exported by the sanitizer runtime (GCC does not ship compiler-rt's allocator_interface.h that declares it).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {

void on_sanitizer_malloc(const volatile void*, std::size_t) { count_one(); }
void on_sanitizer_free(const volatile void*) {}

// Installed before main through a static initialiser of this object file (linked whole into every test binary).
[[maybe_unused]] const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(on_sanitizer_malloc, on_sanitizer_free);

}  // namespace

#else

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void* __libc_valloc(std::size_t size);
void* __libc_pvalloc(std::size_t size);
void __libc_free(void* pointer);

void* malloc(std::size_t size) noexcept {
  count_one();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  count_one();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) noexcept {
  count_one();
  return __libc_realloc(pointer, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count_one();
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count_one();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  count_one();
  void* pointer = __libc_memalign(alignment, size);
  if (pointer == nullptr) return 12;  // ENOMEM
  *out = pointer;
  return 0;
}
void* valloc(std::size_t size) noexcept {
  count_one();
  return __libc_valloc(size);
}
void* pvalloc(std::size_t size) noexcept {
  count_one();
  return __libc_pvalloc(size);
}
void free(void* pointer) noexcept { __libc_free(pointer); }
}

// operator new would reach malloc anyway; replacing it keeps the count exact if libstdc++ ever stops doing so.
void* operator new(std::size_t size) {
  void* pointer = malloc(size == 0 ? 1 : size);
  if (pointer == nullptr) throw std::bad_alloc();
  return pointer;
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return malloc(size == 0 ? 1 : size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return malloc(size == 0 ? 1 : size); }
void* operator new(std::size_t size, std::align_val_t alignment) {
  void* pointer = aligned_alloc(static_cast<std::size_t>(alignment), size == 0 ? 1 : size);
  if (pointer == nullptr) throw std::bad_alloc();
  return pointer;
}
void* operator new[](std::size_t size, std::align_val_t alignment) { return operator new(size, alignment); }
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return aligned_alloc(static_cast<std::size_t>(alignment), size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return aligned_alloc(static_cast<std::size_t>(alignment), size == 0 ? 1 : size);
}
void operator delete(void* pointer) noexcept { free(pointer); }
void operator delete[](void* pointer) noexcept { free(pointer); }
void operator delete(void* pointer, std::size_t) noexcept { free(pointer); }
void operator delete[](void* pointer, std::size_t) noexcept { free(pointer); }
void operator delete(void* pointer, std::align_val_t) noexcept { free(pointer); }
void operator delete[](void* pointer, std::align_val_t) noexcept { free(pointer); }
void operator delete(void* pointer, std::size_t, std::align_val_t) noexcept { free(pointer); }
void operator delete[](void* pointer, std::size_t, std::align_val_t) noexcept { free(pointer); }
void operator delete(void* pointer, const std::nothrow_t&) noexcept { free(pointer); }
void operator delete[](void* pointer, const std::nothrow_t&) noexcept { free(pointer); }
void operator delete(void* pointer, std::align_val_t, const std::nothrow_t&) noexcept { free(pointer); }
void operator delete[](void* pointer, std::align_val_t, const std::nothrow_t&) noexcept { free(pointer); }

#endif
