// The only merge translation unit that includes OpenVDB (slow to compile: keep it so).
#include "merge/VolumetricMerge.h"

#include "core/Error.h"
#include "deform/SegmentAdjacency.h"
#include "vdr/ZoneField.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/LevelSetFilter.h>
#include <openvdb/tools/LevelSetRebuild.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <set>

namespace zm {
namespace {

using openvdb::FloatGrid;
using openvdb::Int32Grid;

void checkCancel(const std::atomic<bool>* cancel) {
    if (cancel && cancel->load()) throw CancelledError();
}

/// Level set of a closed mesh with its interior filled, optionally with the index of the
/// closest face for every voxel.
FloatGrid::Ptr toLevelSet(const TriangleMesh& mesh, const openvdb::math::Transform& xform,
                          Int32Grid* closestFace = nullptr) {
    std::vector<openvdb::Vec3s> points;
    points.reserve(mesh.vertices.size());
    for (const Vec3& v : mesh.vertices) {
        const openvdb::Vec3d p = xform.worldToIndex(openvdb::Vec3d(v.x(), v.y(), v.z()));
        points.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
    }
    std::vector<openvdb::Vec4I> polys;
    polys.reserve(mesh.faces.size());
    for (const Tri& t : mesh.faces)
        polys.emplace_back(t[0], t[1], t[2], openvdb::util::INVALID_IDX);
    openvdb::tools::QuadAndTriangleDataAdapter<openvdb::Vec3s, openvdb::Vec4I> adapter(points, polys);
    auto grid = openvdb::tools::meshToVolume<FloatGrid>(adapter, xform, 3.0f, std::numeric_limits<float>::max(), 0,
                                                       closestFace);
    grid->setGridClass(openvdb::GRID_LEVEL_SET);
    return grid;
}

/// Turns the voxels for which `remove(worldPoint, value, ijk)` is true to the outside
/// and rebuilds a proper narrow-band level set. Returns the number of voxels removed.
template <typename Predicate>
long long carve(FloatGrid::Ptr& grid, Predicate remove, const std::atomic<bool>* cancel,
                std::vector<openvdb::Coord>* removedOut = nullptr) {
    std::mutex removedMutex;
    using LeafIter = FloatGrid::TreeType::LeafIter;
    std::vector<FloatGrid::TreeType::LeafNodeType*> leaves;
    grid->tree().getNodes(leaves);
    std::atomic<long long> removed{0};
    const float outside = static_cast<float>(grid->voxelSize()[0]);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, leaves.size()), [&](const auto& range) {
        if (cancel && cancel->load()) return;
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
            for (auto it = leaves[i]->beginValueOn(); it; ++it) {
                const float value = *it;
                if (value > outside) continue;
                const openvdb::Vec3d w = grid->transform().indexToWorld(it.getCoord());
                if (remove(Vec3(w.x(), w.y(), w.z()), it.getCoord())) {
                    it.setValue(std::max(outside, std::abs(value)));
                    ++removed;
                    if (removedOut) {
                        std::lock_guard<std::mutex> lock(removedMutex);
                        removedOut->push_back(it.getCoord());
                    }
                }
            }
        }
    });
    (void)sizeof(LeafIter);
    checkCancel(cancel);
    // Interior tiles (deep inside, not leaves) are not visited: restricted regions there
    // are caught by voxelizing their leaves first.
    if (removed > 0) {
        grid = openvdb::tools::levelSetRebuild(*grid, 0.0f, 3.0f, 3.0f);
        grid->setGridClass(openvdb::GRID_LEVEL_SET);
    }
    return removed;
}

openvdb::Coord voxelOf(const openvdb::math::Transform& xform, const Vec3& p) {
    return xform.worldToIndexNodeCentered(openvdb::Vec3d(p.x(), p.y(), p.z()));
}

/// Segment of the face a closest-face grid names at a voxel, or -1.
int segmentAt(const Int32Grid& closest, const std::vector<int>& faceSegments, const openvdb::Coord& ijk) {
    const int f = closest.tree().getValue(ijk);
    return f >= 0 && f < static_cast<int>(faceSegments.size()) ? faceSegments[f] : -1;
}

/// The animal's cut surface: carved voxels with a kept interior voxel as a 6-neighbour.
std::vector<openvdb::Coord> cutSurface(const FloatGrid& carved, const std::vector<openvdb::Coord>& removed) {
    std::vector<openvdb::Coord> out;
    auto acc = carved.getConstAccessor();
    for (const openvdb::Coord& c : removed)
        for (int axis = 0; axis < 3; ++axis)
            for (int s : {-1, 1}) {
                openvdb::Coord n = c;
                n[axis] += s;
                if (acc.getValue(n) < 0) {
                    out.push_back(c);
                    axis = 3;
                    break;
                }
            }
    return out;
}

/// Section 7.3's three conditions for every base segment paired by a correspondence.
std::vector<RemovalDecision> decideRemovals(const MergeInputs& in, const FloatGrid& base, const Int32Grid& baseClosest,
                                            const std::vector<FloatGrid::Ptr>& animals,
                                            const std::vector<Int32Grid::Ptr>& animalClosest,
                                            const std::vector<std::vector<openvdb::Coord>>& cuts, const ZoneField& zones) {
    const DenseSegmentation dense = densify(in.baseFaceSegments);
    std::map<int, std::set<int>> adjacent;  // base segment id → adjacent segment ids
    for (const SegmentContact& k : segmentContacts(in.base, dense.faceSegment, dense.count())) {
        adjacent[dense.ids[k.a]].insert(dense.ids[k.b]);
        adjacent[dense.ids[k.b]].insert(dense.ids[k.a]);
    }
    const auto& xform = base.transform();
    auto baseAcc = base.getConstAccessor();
    std::vector<RemovalDecision> decisions;
    for (std::size_t k = 0; k < animals.size() && k < in.correspondences.size(); ++k) {
        const TriangleMesh& animal = in.animals[k];
        const std::vector<int>& animalSegments = in.animalFaceSegments.at(k);
        if (animalSegments.size() != animal.faces.size())
            throw UsageError("", "merge: animal " + std::to_string(k) + " needs one segment per face for automatic removals");
        auto animalAcc = animals[k]->getConstAccessor();
        std::map<int, int> partners;  // base segment → animal segments paired with it
        for (const auto& [a, b] : in.correspondences[k]) ++partners[b];
        for (const auto& [a, b] : in.correspondences[k]) {
            RemovalDecision d;
            d.baseSegment = b, d.animal = static_cast<int>(k), d.animalSegment = a;
            // (2) one animal segment replaces b (a horse's leg a chair's leg): when several
            // animal segments share b (many-to-one pairs), none of them replaces it.
            d.manyToOne = partners[b] > 1;
            // (1) a gash revealed: cut-surface voxels of any animal that b hides (inside b
            // or within a voxel of its surface, where the cut meets b).
            const float hidden = static_cast<float>(1.5 * base.voxelSize()[0]);
            for (const auto& cut : cuts)
                for (const openvdb::Coord& c : cut)
                    if (baseAcc.getValue(c) < hidden && segmentAt(baseClosest, in.baseFaceSegments, c) == b) ++d.gashVoxels;
            d.revealsGash = d.gashVoxels > 0;
            // (3) a overlaps every segment adjacent to b.
            std::set<int> overlapped;
            for (std::size_t f = 0; f < animal.faces.size(); ++f) {
                if (animalSegments[f] != a) continue;
                for (int v : animal.faces[f]) {
                    const openvdb::Coord c = voxelOf(xform, animal.vertices[v]);
                    if (baseAcc.getValue(c) < 0 && zones.zone(animal.vertices[v]) >= 0)
                        overlapped.insert(segmentAt(baseClosest, in.baseFaceSegments, c));
                }
            }
            for (std::size_t f = 0; f < in.base.faces.size(); ++f) {
                const int s = in.baseFaceSegments[f];
                if (!adjacent[b].count(s) || overlapped.count(s)) continue;
                for (int v : in.base.faces[f]) {
                    const openvdb::Coord c = voxelOf(xform, in.base.vertices[v]);
                    if (animalAcc.getValue(c) < 0 && segmentAt(*animalClosest[k], animalSegments, c) == a) {
                        overlapped.insert(s);
                        break;
                    }
                }
            }
            for (int s : adjacent[b])
                if (!overlapped.count(s)) d.adjacentNotOverlapped.push_back(s);
            d.removed = !d.manyToOne && !d.revealsGash && d.adjacentNotOverlapped.empty();
            decisions.push_back(d);
        }
    }
    return decisions;
}

TriangleMesh toMesh(const FloatGrid& grid) {
    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> tris;
    std::vector<openvdb::Vec4I> quads;
    openvdb::tools::volumeToMesh(grid, points, tris, quads, 0.0, 0.0, true);
    TriangleMesh m;
    m.vertices.reserve(points.size());
    for (const auto& p : points) m.vertices.emplace_back(p.x(), p.y(), p.z());
    // OpenVDB's winding faces inward: reverse while converting.
    for (const auto& t : tris) m.faces.emplace_back(t[2], t[1], t[0]);
    for (const auto& q : quads) {
        // Split along the shorter diagonal for better triangles.
        const double d02 = (m.vertices[q[0]] - m.vertices[q[2]]).squaredNorm();
        const double d13 = (m.vertices[q[1]] - m.vertices[q[3]]).squaredNorm();
        if (d02 <= d13) {
            m.faces.emplace_back(q[2], q[1], q[0]);
            m.faces.emplace_back(q[3], q[2], q[0]);
        } else {
            m.faces.emplace_back(q[3], q[1], q[0]);
            m.faces.emplace_back(q[3], q[2], q[1]);
        }
    }
    return m;
}

}  // namespace

MergeResult mergeVolumetric(const MergeInputs& in, const MergeOptions& options, const ProgressCallback& progress,
                            const std::atomic<bool>* cancel) {
    const auto start = std::chrono::steady_clock::now();
    auto report = [&](double f, const char* stage) {
        if (progress) progress(f, stage);
        checkCancel(cancel);
    };
    if (in.base.empty()) throw UsageError("", "merge: the base mesh is empty");
    if (in.baseFaceLabels.size() != in.base.faces.size())
        throw UsageError("", "merge: one VDR label per base face is needed");
    Eigen::AlignedBox3d box = in.base.bounds();
    for (const TriangleMesh& a : in.animals) box.extend(a.bounds());
    const double diagonal = box.diagonal().norm();
    const double voxel = options.voxelSize > 0 ? options.voxelSize : diagonal / 256.0;
    if (!(voxel > 0) || !std::isfinite(voxel)) throw UsageError("", "merge: invalid voxel size");
    const Vec3 extent = box.sizes() / voxel;
    const double dense = (extent.x() + 8) * (extent.y() + 8) * (extent.z() + 8);
    if (dense > options.maxVoxels)
        throw UsageError("", "merge: voxel size " + std::to_string(voxel) + " needs about " +
                                 std::to_string(static_cast<long long>(dense)) + " voxels (limit " +
                                 std::to_string(static_cast<long long>(options.maxVoxels)) +
                                 "); choose a larger --voxel (at least " +
                                 std::to_string(voxel * std::cbrt(dense / options.maxVoxels)) + ")");
    static std::once_flag once;
    std::call_once(once, [] { openvdb::initialize(); });
    const auto xform = openvdb::math::Transform::createLinearTransform(voxel);
    MergeResult result;
    result.stats.voxelSize = voxel;

    report(0.05, "base to volume");
    Int32Grid::Ptr closest = Int32Grid::create(-1);
    FloatGrid::Ptr base = toLevelSet(in.base, *xform, closest.get());

    // The zone field of the (deformed) base decides what of the animal stays (Eq. 1).
    report(0.15, "zones");
    ZoneField zones(in.base, in.baseFaceLabels);
    std::vector<FloatGrid::Ptr> animals;
    std::vector<Int32Grid::Ptr> animalClosest;
    std::vector<std::vector<openvdb::Coord>> cuts;
    for (std::size_t a = 0; a < in.animals.size(); ++a) {
        report(0.2 + 0.3 * a / in.animals.size(), "animal to volume");
        animalClosest.push_back(Int32Grid::create(-1));
        FloatGrid::Ptr animal = toLevelSet(in.animals[a], *xform, in.automaticRemovals ? animalClosest.back().get() : nullptr);
        animal->tree().voxelizeActiveTiles();  // so the zone pass sees the deep interior too
        std::vector<openvdb::Coord> removed;
        result.stats.restrictedAnimalVoxels += carve(
            animal, [&](const Vec3& p, const openvdb::Coord&) { return zones.zone(p) < 0; }, cancel,
            in.automaticRemovals ? &removed : nullptr);
        cuts.push_back(in.automaticRemovals ? cutSurface(*animal, removed) : std::vector<openvdb::Coord>{});
        animals.push_back(animal);
    }

    std::set<int> removedSegments(in.removeBaseSegments.begin(), in.removeBaseSegments.end());
    if (in.automaticRemovals) {
        report(0.5, "removal decisions");
        result.stats.removals = decideRemovals(in, *base, *closest, animals, animalClosest, cuts, zones);
        for (const RemovalDecision& d : result.stats.removals)
            if (d.removed) removedSegments.insert(d.baseSegment);
    }
    result.stats.removedBaseSegments.assign(removedSegments.begin(), removedSegments.end());
    if (!removedSegments.empty()) {
        report(0.55, "base removals");
        result.stats.removedBaseVoxels = carve(base, [&](const Vec3&, const openvdb::Coord& ijk) {
            return removedSegments.count(segmentAt(*closest, in.baseFaceSegments, ijk)) > 0;
        }, cancel);
    }

    FloatGrid::Ptr merged = base->deepCopy();
    FloatGrid::Ptr animalsUnion;
    for (FloatGrid::Ptr& animal : animals) {
        if (!animalsUnion) animalsUnion = animal->deepCopy();
        else openvdb::tools::csgUnion(*animalsUnion, *animal->deepCopy());
        openvdb::tools::csgUnion(*merged, *animal);
    }

    if (animalsUnion && options.smoothingIterations > 0) {
        report(0.7, "seam smoothing");
        // Mask: 1 where both the base and an animal surface are near (the seam).
        const float width = static_cast<float>(options.seamWidthVoxels * voxel);
        FloatGrid::Ptr mask = FloatGrid::create(0.0f);
        mask->setTransform(xform->copy());
        auto baseAcc = base->getConstAccessor();
        auto animalAcc = animalsUnion->getConstAccessor();
        auto maskAcc = mask->getAccessor();
        for (auto it = merged->cbeginValueOn(); it; ++it) {
            const openvdb::Coord ijk = it.getCoord();
            if (std::abs(baseAcc.getValue(ijk)) < width && std::abs(animalAcc.getValue(ijk)) < width) {
                maskAcc.setValue(ijk, 1.0f);
                ++result.stats.seamVoxels;
            }
        }
        if (result.stats.seamVoxels > 0) {
            openvdb::tools::LevelSetFilter<FloatGrid, FloatGrid> filter(*merged);
            for (int i = 0; i < options.smoothingIterations; ++i) {
                filter.meanCurvature(mask.get());
                checkCancel(cancel);
            }
        }
    }
    report(0.85, "meshing");
    result.mesh = toMesh(*merged);
    result.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report(1.0, "done");
    return result;
}

}  // namespace zm
