// SPDX-License-Identifier: BSD-3-Clause
// Replaces the global operator new and delete (see heap_counter.hpp). Only the plain and nothrow
// forms are replaced; the over-aligned forms keep the library's own implementation, which
// nothing physplan allocates uses.
#include "heap_counter.hpp"

#include <benchmark/benchmark.h>
#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>

namespace {
std::atomic<std::int64_t> g_allocations{0};
std::atomic<std::int64_t> g_live_bytes{0};

void* counted_malloc(std::size_t size) noexcept {
  void* p = std::malloc(size == 0 ? 1 : size);
  if (p != nullptr) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    g_live_bytes.fetch_add(static_cast<std::int64_t>(malloc_usable_size(p)),
                           std::memory_order_relaxed);
  }
  return p;
}

void counted_free(void* p) noexcept {
  if (p == nullptr) return;
  g_live_bytes.fetch_sub(static_cast<std::int64_t>(malloc_usable_size(p)),
                         std::memory_order_relaxed);
  std::free(p);
}

void* counted_new(std::size_t size) {
  void* p = counted_malloc(size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

// Runs before main(): no mmap'd chunks and no trimming, unless PHYSPLAN_BENCH_SYSTEM_MALLOC=1.
const bool kMallocRetains = [] {
  const char* system = std::getenv("PHYSPLAN_BENCH_SYSTEM_MALLOC");
  const bool retain = system == nullptr || std::strcmp(system, "1") != 0;
  if (retain) {
    mallopt(M_MMAP_MAX, 0);         // every chunk from the heap, so a free keeps its pages
    mallopt(M_TRIM_THRESHOLD, -1);  // and the heap is never given back to the kernel
  }
  benchmark::AddCustomContext(
      "malloc",
      retain
          ? "retain (freed pages stay mapped; PHYSPLAN_BENCH_SYSTEM_MALLOC=1 for glibc's defaults)"
          : "glibc defaults (PHYSPLAN_BENCH_SYSTEM_MALLOC=1)");
  return retain;
}();
}  // namespace

namespace physplan::bench {
HeapCounts heap_counts() {
  return {g_allocations.load(std::memory_order_relaxed),
          g_live_bytes.load(std::memory_order_relaxed)};
}
}  // namespace physplan::bench

void* operator new(std::size_t size) { return counted_new(size); }
void* operator new[](std::size_t size) { return counted_new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return counted_malloc(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return counted_malloc(size);
}
void operator delete(void* p) noexcept { counted_free(p); }
void operator delete[](void* p) noexcept { counted_free(p); }
void operator delete(void* p, std::size_t) noexcept { counted_free(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { counted_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { counted_free(p); }
