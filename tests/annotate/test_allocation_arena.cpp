// The allocation arena of CGAL's skeleton flow (app/engine/annotate/AllocationArena.h,
// issue 16: a reproducible rig): inside a scope, addresses rise in the order of the
// allocations, freed blocks come back last in first out by size, and the next scope hands
// out the very same addresses; outside a scope the allocator is operator new. And the
// point of it: the curve skeleton of one mesh is the same, to the bit, when it is computed
// twice in one process with the heap disturbed in between (other threads allocating and
// freeing), which is what the studio does when a designer imports or re-annotates.
#include "annotate/AllocationArena.h"
#include "annotate/CgalBackend.h"
#include "library/DefaultLibrary.h"

#include <QtTest>

#include <cstdint>
#include <cstring>
#include <memory>
#include <random>
#include <thread>
#include <vector>

using namespace zm;
using namespace zm::cgal;

namespace {

/// Allocations and frees of random sizes on several threads, left half in place: a heap
/// whose layout differs from the one the first skeleton saw.
std::vector<std::unique_ptr<char[]>> disturbHeap(unsigned seed) {
    std::vector<std::unique_ptr<char[]>> kept;
    std::vector<std::thread> threads;
    for (int t = 0; t < 3; ++t)
        threads.emplace_back([seed, t] {
            std::mt19937 rng(seed + t);
            std::vector<std::unique_ptr<char[]>> blocks;
            for (int k = 0; k < 20000; ++k) {
                blocks.emplace_back(new char[16 + rng() % 4096]);
                if (rng() % 3 == 0) blocks.erase(blocks.begin() + static_cast<long>(rng() % blocks.size()));
            }
        });
    for (std::thread& t : threads) t.join();
    std::mt19937 rng(seed);
    for (int k = 0; k < 5000; ++k) kept.emplace_back(new char[16 + rng() % 2048]);
    for (std::size_t k = 0; k < kept.size(); k += 2) kept[k].reset();
    return kept;
}

bool sameSkeleton(const CurveSkeleton& a, const CurveSkeleton& b) {
    if (a.points.size() != b.points.size() || a.edges != b.edges || a.meshVertices != b.meshVertices) return false;
    for (std::size_t k = 0; k < a.points.size(); ++k)
        if (std::memcmp(a.points[k].data(), b.points[k].data(), 3 * sizeof(double)) != 0) return false;
    return true;
}

}  // namespace

class TestAllocationArena : public QObject {
    Q_OBJECT
private slots:
    void addressesRiseInAllocationOrderAndRepeatPerScope() {
        std::vector<char*> first, second;
        for (int run = 0; run < 2; ++run) {
            AllocationArena::Scope scope;
            std::vector<char*>& got = run == 0 ? first : second;
            for (std::size_t bytes : {24, 100, 8, 48, 48, 1000}) {
                auto* p = static_cast<char*>(AllocationArena::allocate(bytes));
                QVERIFY(p != nullptr);
                QVERIFY(AllocationArena::owns(p));
                QCOMPARE(reinterpret_cast<std::uintptr_t>(p) % AllocationArena::kAlignment, std::uintptr_t(0));
                if (!got.empty()) QVERIFY(p > got.back());  // bumped upwards
                std::memset(p, 0xab, bytes);                 // writable
                got.push_back(p);
            }
            // Rounded to 16: 24 → 32, 100 → 112, 8 → 16, 48, 48.
            QCOMPARE(got[1] - got[0], std::ptrdiff_t(32));
            QCOMPARE(got[2] - got[1], std::ptrdiff_t(112));
            QCOMPARE(got[3] - got[2], std::ptrdiff_t(16));
        }
        QCOMPARE(second, first);  // a new scope starts from the same address
    }

    void freedBlocksComeBackLastInFirstOutBySize() {
        AllocationArena::Scope scope;
        void* a = AllocationArena::allocate(40);
        void* b = AllocationArena::allocate(40);
        void* c = AllocationArena::allocate(200);
        AllocationArena::release(a, 40);
        AllocationArena::release(b, 48);  // same rounded size (48)
        AllocationArena::release(c, 200);
        QCOMPARE(AllocationArena::allocate(33), b);  // the last freed 48-byte block
        QCOMPARE(AllocationArena::allocate(48), a);
        QCOMPARE(AllocationArena::allocate(200), c);
        void* d = AllocationArena::allocate(48);  // free list empty: bumped past c
        QVERIFY(d > c);
    }

    void outsideAScopeTheAllocatorIsOperatorNew() {
        QCOMPARE(AllocationArena::allocate(64), nullptr);
        ArenaAllocator<double> alloc;
        double* p = alloc.allocate(10);
        QVERIFY(!AllocationArena::owns(p));
        p[9] = 1.5;
        alloc.deallocate(p, 10);
        // Inside a scope the same allocator takes from the arena, and std containers work.
        AllocationArena::Scope scope;
        std::vector<int, ArenaAllocator<int>> v;
        for (int k = 0; k < 1000; ++k) v.push_back(k);
        QVERIFY(AllocationArena::owns(v.data()));
        QCOMPARE(v[999], 999);
    }

    void theSkeletonIsTheSameTwiceInOneProcess() {
        // The default dog: closed, manifold, one piece, a skeleton in about a second.
        const Shape dog = makeDefaultShape("dog");
        const CurveSkeleton first = meanCurvatureSkeleton(dog.mesh);
        QVERIFY(first.points.size() > 5);
        for (unsigned seed : {1u, 2u}) {
            auto kept = disturbHeap(seed);
            const CurveSkeleton again = meanCurvatureSkeleton(dog.mesh);
            QVERIFY2(sameSkeleton(first, again),
                     qPrintable(QStringLiteral("run after disturbance %1: %2 joints against %3")
                                    .arg(seed)
                                    .arg(again.points.size())
                                    .arg(first.points.size())));
        }
    }
};

QTEST_GUILESS_MAIN(TestAllocationArena)
#include "test_allocation_arena.moc"
