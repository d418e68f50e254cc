#pragma once
// Counting heap allocations in a test program: include this header in exactly
// one .cc of the program (it replaces the global operator new and delete for
// the whole program), then compare AllocationCount() before and after the
// code that must not allocate. Every plain form of new and delete goes through
// malloc and free, so memory allocated by one form and freed by another (as
// LLVM's code in Mesa does) matches. The C allocator itself is not counted.

#include <atomic>
#include <cstdlib>
#include <new>

namespace uchile::testing {
inline std::atomic<long> g_allocation_count{0};
/// operator new calls so far, in this program.
inline long AllocationCount() { return g_allocation_count.load(); }
}  // namespace uchile::testing

namespace uchile::testing::detail {
inline void* Allocate(std::size_t size) noexcept {
  ++g_allocation_count;
  return std::malloc(size == 0 ? 1 : size);
}
inline void* AllocateOrThrow(std::size_t size) {
  if (void* p = Allocate(size)) return p;
  throw std::bad_alloc();
}
}  // namespace uchile::testing::detail

void* operator new(std::size_t size) { return uchile::testing::detail::AllocateOrThrow(size); }
void* operator new[](std::size_t size) { return uchile::testing::detail::AllocateOrThrow(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return uchile::testing::detail::Allocate(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return uchile::testing::detail::Allocate(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
