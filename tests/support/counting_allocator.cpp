#include "counting_allocator.hpp"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define OW_TEST_COUNT_MALLOC 0  // the sanitizer owns malloc
#elif defined(__GLIBC__)
#define OW_TEST_COUNT_MALLOC 1
#else
#define OW_TEST_COUNT_MALLOC 0
#endif

namespace {
std::atomic<long> g_news{0};
std::atomic<long> g_mallocs{0};
std::atomic<const void*> g_touched{nullptr};
}  // namespace

#if OW_TEST_COUNT_MALLOC
// every entry point that hands out memory (the compiler turns malloc + memset into calloc)
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_calloc(std::size_t n, std::size_t size);
extern "C" void* __libc_realloc(void* p, std::size_t size);
extern "C" void* malloc(std::size_t size) noexcept {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t n, std::size_t size) noexcept {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t size) noexcept {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
#endif

void* operator new(std::size_t n) {
  g_news.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  g_news.fetch_add(1, std::memory_order_relaxed);
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

namespace ow::test {

long newCount() noexcept {
  return g_news.load(std::memory_order_relaxed);
}

bool countsMalloc() noexcept {
  return OW_TEST_COUNT_MALLOC != 0;
}

long mallocCount() noexcept {
  return g_mallocs.load(std::memory_order_relaxed);
}

void touch(const void* p) noexcept {
  g_touched.store(p, std::memory_order_relaxed);
}

}  // namespace ow::test
