#include "groove/testing/allocation_counter.hpp"

#include <cstdlib>

namespace {
thread_local std::size_t g_allocations = 0;
}

#if defined(__SANITIZE_ADDRESS__)
// Under AddressSanitizer (make test-asan) the heap must stay ASan's alone. With malloc & co.
// replaced below, ASan still serves operator new and posix_memalign itself, so the counter missed
// operator new, and a block MuJoCo (the model tests' oracle) takes with posix_memalign reached
// glibc's free through the replaced free() and aborted ("munmap_chunk(): invalid pointer", in
// mj_loadXML). ASan's allocation hook counts instead: it is called for every block ASan hands out
// (malloc, calloc, realloc, operator new, and the aligned ones, which the replacement misses).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void count_allocation(const volatile void*, std::size_t) { ++g_allocations; }
void ignore_free(const volatile void*) {}
const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(count_allocation, ignore_free);
}  // namespace
#else
// glibc's real allocator entry points; replacing malloc & co. in the program and forwarding to them
// catches every allocation path (operator new calls malloc in libstdc++).
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void __libc_free(void* ptr);
}

extern "C" {
void* malloc(std::size_t size) {
  ++g_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  ++g_allocations;
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, std::size_t size) {
  ++g_allocations;
  return __libc_realloc(ptr, size);
}
void free(void* ptr) { __libc_free(ptr); }
}
#endif

namespace groove::testing {

AllocationCounter::AllocationCounter() : start_(g_allocations) {}
AllocationCounter::~AllocationCounter() = default;
std::size_t AllocationCounter::count() const { return g_allocations - start_; }

}  // namespace groove::testing
