// The negative control of the embedded symbol rules: code a controller library must not contain. Each use below
// must be named by check_forbidden_symbols_refuse.cmake; it is compiled for the Cortex-M4, never linked.
#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>

#include <new>

// newlib declares posix_memalign only for POSIX builds; the symbol is what matters here.
extern "C" int posix_memalign(void** memory, size_t alignment, size_t size);

void* uses_heap(char* text, unsigned long size) {
  void* p = nullptr;
  if (posix_memalign(&p, 16, size) != 0) p = aligned_alloc(16, size);
  void* q = memalign(16, size);
  void* r = valloc(size);
  int* s = new (std::nothrow) int[4];
  void* t = ::operator new(size, std::align_val_t{32}, std::nothrow);
  snprintf(text, 8, "%lu", size);
  free(q);
  free(r);
  delete[] s;
  ::operator delete(t, std::align_val_t{32});
  return p;
}
