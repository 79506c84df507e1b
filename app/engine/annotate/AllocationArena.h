#pragma once
// Allocation in a fixed order of addresses, for CGAL's mean curvature flow skeleton
// (CgalSkeleton.cpp, issue 16: a reproducible rig).
//
// The flow keeps the edges it is going to collapse in std::sets of Polyhedron_3 handles,
// which are pointers, so the skeleton depends on the order of the addresses malloc hands
// out. That order changed from process to process (a glibc heap that grows past 64 MB maps
// its next part wherever ASLR puts it; a thread may get an arena an earlier thread left
// half used): the same mesh and the same command gave a different skeleton about one run
// in ten or fifteen. Inside an AllocationArena::Scope every ArenaAllocator allocation
// comes from one reserved address range, bumped upwards, with freed blocks reused last in,
// first out by size: the addresses then follow the sequence of allocations, which the
// flow makes the same every time.
//
// Include only in CgalSkeleton.cpp, before any CGAL header, where it defines
// CGAL_ALLOCATOR — the default allocator of Polyhedron_3's halfedge data structure.
#include <cstddef>
#include <memory>
#include <new>

namespace zm::cgal {

class AllocationArena {
public:
    /// Makes the arena current on this thread for the scope's lifetime. One scope at a time
    /// in the process (others wait); on exit the arena is emptied for the next scope.
    class Scope {
    public:
        Scope();
        ~Scope();
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;
    };

    /// Memory of `bytes` (a multiple of kAlignment after rounding) from the current
    /// scope's arena, or nullptr when this thread has no scope or the range is exhausted.
    static void* allocate(std::size_t bytes);
    /// True when `p` came from the arena (then it must not go to operator delete).
    static bool owns(const void* p);
    /// Gives a block back to the current scope's free list (ignored outside a scope: the
    /// whole arena is emptied when the scope ends).
    static void release(void* p, std::size_t bytes);

    static constexpr std::size_t kAlignment = alignof(std::max_align_t);
};

/// A standard allocator over AllocationArena, falling back to operator new outside a scope
/// (and for over-aligned types), so that objects of the same types elsewhere keep working.
template <class T>
struct ArenaAllocator {
    using value_type = T;
    ArenaAllocator() noexcept = default;
    template <class U>
    ArenaAllocator(const ArenaAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        const std::size_t bytes = n * sizeof(T);
        if constexpr (alignof(T) <= AllocationArena::kAlignment) {
            if (void* p = AllocationArena::allocate(bytes)) return static_cast<T*>(p);
            return static_cast<T*>(::operator new(bytes));
        } else {
            return static_cast<T*>(::operator new(bytes, std::align_val_t(alignof(T))));
        }
    }
    void deallocate(T* p, std::size_t n) noexcept {
        if constexpr (alignof(T) <= AllocationArena::kAlignment) {
            if (AllocationArena::owns(p)) return AllocationArena::release(p, n * sizeof(T));
            ::operator delete(p);
        } else {
            ::operator delete(p, std::align_val_t(alignof(T)));
        }
    }
    template <class U>
    bool operator==(const ArenaAllocator<U>&) const noexcept { return true; }
    template <class U>
    bool operator!=(const ArenaAllocator<U>&) const noexcept { return false; }
};

}  // namespace zm::cgal
