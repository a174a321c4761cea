// Large allocations of the `rivulet` process on transparent huge pages.
//
// A 2K frame's working buffers (the plate, the AOV planes, the water field, the traced samples,
// the output) are tens of megabytes each and are touched once per frame; with 4 KiB pages the
// kernel's page-fault handling cost about a fifth of a refract comp (docs/benchmarks.md). The
// replacement `operator new` below puts every block of 4 MiB or more on 2 MiB-aligned memory
// marked MADV_HUGEPAGE, which Debian's default THP mode ("madvise") honours; smaller blocks go
// to malloc as before. Blocks are freed with free() either way, so the standard library's
// `operator delete` stays correct. Left out of sanitizer builds, whose runtimes own `new`.
#include <cstddef>
#include <cstdlib>
#include <new>

#include <sys/mman.h>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define RIVULET_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define RIVULET_SANITIZED 1
#endif
#endif

#ifndef RIVULET_SANITIZED

namespace {

constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;
constexpr std::size_t kLargeBlockBytes = std::size_t{4} << 20;

void* allocate(std::size_t bytes) {
  if (bytes >= kLargeBlockBytes) {
    const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    if (void* p = std::aligned_alloc(kHugePageBytes, rounded)) {
      madvise(p, rounded, MADV_HUGEPAGE);  // advice only: 4 KiB pages if it is refused
      return p;
    }
  }
  return std::malloc(bytes == 0 ? 1 : bytes);
}

void* allocate_or_throw(std::size_t bytes) {
  for (;;) {
    if (void* p = allocate(bytes)) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

void* operator new(std::size_t bytes) {
  return allocate_or_throw(bytes);
}
void* operator new[](std::size_t bytes) {
  return allocate_or_throw(bytes);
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

#endif  // RIVULET_SANITIZED
