#include "annotate/AllocationArena.h"

#include <sys/mman.h>

#include <algorithm>
#include <mutex>
#include <utility>
#include <vector>

namespace zm::cgal {
namespace {

/// One reserved range of addresses for the whole process (MAP_NORESERVE: only the pages
/// touched use memory, and they are returned when a scope ends). Reused by every scope, so
/// that the same allocations get even the same addresses in every run.
struct Region {
    char* base = nullptr;
    std::size_t reserved = 0, used = 0;
    std::vector<std::pair<std::size_t, void*>> freeLists;  ///< block size → last freed block

    Region() {
        // The flow on a 30k-face mesh touches tens of MB; the range is far larger so that
        // no real mesh exhausts it (an exhausted arena falls back to operator new).
        for (std::size_t gib : {64, 16, 4, 1}) {
            const std::size_t bytes = gib << 30;
            void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
            if (p != MAP_FAILED) {
                base = static_cast<char*>(p), reserved = bytes;
                return;
            }
        }
    }
};

Region& region() {
    static Region r;
    return r;
}

std::mutex& scopeMutex() {
    static std::mutex m;
    return m;
}

thread_local bool inScope = false;

std::size_t rounded(std::size_t bytes) {
    const std::size_t a = AllocationArena::kAlignment;
    return (std::max(bytes, sizeof(void*)) + a - 1) / a * a;
}

}  // namespace

AllocationArena::Scope::Scope() {
    scopeMutex().lock();
    inScope = true;
}

AllocationArena::Scope::~Scope() {
    Region& r = region();
    if (r.base && r.used > 0) madvise(r.base, r.used, MADV_DONTNEED);  // the pages go back, zeroed
    r.used = 0;
    r.freeLists.clear();
    inScope = false;
    scopeMutex().unlock();
}

void* AllocationArena::allocate(std::size_t bytes) {
    if (!inScope) return nullptr;
    Region& r = region();
    if (!r.base) return nullptr;
    const std::size_t size = rounded(bytes);
    for (auto& [blockSize, head] : r.freeLists)
        if (blockSize == size && head) {
            void* p = head;
            head = *static_cast<void**>(p);
            return p;
        }
    if (size > r.reserved - r.used) return nullptr;
    void* p = r.base + r.used;
    r.used += size;
    return p;
}

bool AllocationArena::owns(const void* p) {
    const Region& r = region();
    const char* c = static_cast<const char*>(p);
    return r.base && c >= r.base && c < r.base + r.reserved;
}

void AllocationArena::release(void* p, std::size_t bytes) {
    if (!inScope || !p) return;
    Region& r = region();
    const std::size_t size = rounded(bytes);
    for (auto& [blockSize, head] : r.freeLists)
        if (blockSize == size) {
            *static_cast<void**>(p) = head;
            head = p;
            return;
        }
    *static_cast<void**>(p) = nullptr;
    r.freeLists.emplace_back(size, p);
}

}  // namespace zm::cgal
