// The only merge translation unit that includes OpenVDB (slow to compile: keep it so).
#include "merge/VolumetricMerge.h"
#include "vdr/ReplacedSegments.h"

#include "core/Error.h"
#include "deform/SegmentAdjacency.h"
#include "merge/SurfaceSnapping.h"
#include "vdr/MeshQuery.h"
#include "vdr/ZoneField.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/LevelSetFilter.h>
#include <openvdb/tools/LevelSetRebuild.h>
#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/Morphology.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <set>

namespace zm {
namespace {

using openvdb::FloatGrid;
using openvdb::Int32Grid;

/// A shape's surface this close (in voxels) to its own cuts and removals is not snapped.
constexpr int kNearCutVoxels = 2;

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

/// Area of the cut that removing base segment b would leave in the rest of the base and
/// that no animal hides: kept interior voxels next to removed ones, more than 1.5 voxels
/// outside every animal. Removing a vase's outer "body" leaves the voxel boundary between
/// it and the "inside" as the whole visible vase.
double exposedBaseCut(const FloatGrid& base, const Int32Grid& closest, const std::vector<int>& faceSegments, int b,
                      const std::vector<FloatGrid::Ptr>& animals) {
    std::vector<const FloatGrid::TreeType::LeafNodeType*> leaves;
    base.tree().getNodes(leaves);
    const float hidden = static_cast<float>(1.5 * base.voxelSize()[0]);
    std::atomic<long long> exposed{0};
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, leaves.size()), [&](const auto& range) {
        auto baseAcc = base.getConstAccessor();
        auto closestAcc = closest.getConstAccessor();
        std::vector<FloatGrid::ConstAccessor> animalAcc;
        for (const auto& a : animals) animalAcc.push_back(a->getConstAccessor());
        auto segment = [&](const openvdb::Coord& c) {
            const int f = closestAcc.getValue(c);
            return f >= 0 && f < static_cast<int>(faceSegments.size()) ? faceSegments[f] : -1;
        };
        long long count = 0;
        for (std::size_t i = range.begin(); i != range.end(); ++i)
            for (auto it = leaves[i]->cbeginValueOn(); it; ++it) {
                const openvdb::Coord ijk = it.getCoord();
                if (*it >= 0 || segment(ijk) == b) continue;
                bool cut = false;
                for (int axis = 0; axis < 3 && !cut; ++axis)
                    for (int side : {-1, 1}) {
                        openvdb::Coord n = ijk;
                        n[axis] += side;
                        if (baseAcc.getValue(n) < 0 && segment(n) == b) cut = true;
                    }
                if (!cut) continue;
                bool covered = false;
                for (auto& acc : animalAcc) covered |= acc.getValue(ijk) < hidden;
                count += !covered;
            }
        exposed += count;
    });
    const double voxel = base.voxelSize()[0];
    return static_cast<double>(exposed.load()) * voxel * voxel;
}

double segmentArea(const TriangleMesh& mesh, const std::vector<int>& faceSegments, int b) {
    double area = 0;
    for (int f = 0; f < mesh.faceCount(); ++f)
        if (faceSegments[f] == b) area += mesh.faceArea(f);
    return area;
}

/// Where the design stands: the lowest point along `up` of the base and of the kept
/// (not restricted) animal vertices, and the band above it that counts as on the floor.
struct Floor {
    double level = 0, band = 0;
    bool touches(const Vec3& p, const Vec3& up) const { return up.dot(p) <= level + band; }
};

Floor designFloor(const MergeInputs& in, const ZoneField& zones, double voxelSize) {
    const Vec3 up = in.up.vector();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vec3& v : in.base.vertices) lo = std::min(lo, up.dot(v)), hi = std::max(hi, up.dot(v));
    const double baseLow = lo;
    for (const TriangleMesh& animal : in.animals)
        for (const Vec3& v : animal.vertices)
            if (up.dot(v) < lo && zones.zone(v) >= 0) lo = up.dot(v);
    return {lo, std::max(voxelSize, 0.01 * (hi - baseLow))};
}

/// Condition (4): b is on the floor and no kept vertex of animal segment a is.
bool removesSupport(const MergeInputs& in, std::size_t animal, int a, int b, const Floor& floor, const ZoneField& zones) {
    const Vec3 up = in.up.vector();
    bool baseOnFloor = false;
    for (std::size_t f = 0; f < in.base.faces.size() && !baseOnFloor; ++f)
        if (in.baseFaceSegments[f] == b)
            for (int v : in.base.faces[f]) baseOnFloor = baseOnFloor || floor.touches(in.base.vertices[v], up);
    if (!baseOnFloor) return false;
    const TriangleMesh& mesh = in.animals[animal];
    const std::vector<int>& segments = in.animalFaceSegments[animal];
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
        if (segments[f] == a)
            for (int v : mesh.faces[f])
                if (floor.touches(mesh.vertices[v], up) && zones.zone(mesh.vertices[v]) >= 0) return false;
    return true;
}

/// Section 7.3's three conditions for every base segment paired by a correspondence,
/// condition 1 read for the base as well (no large exposed cut, exposedBaseCut), and the
/// support condition (removesSupport).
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
    const Floor floor = designFloor(in, zones, base.voxelSize()[0]);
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
            for (std::size_t f = 0; f < in.base.faces.size() && !d.functional; ++f)
                d.functional = in.baseFaceSegments[f] == b && in.baseFaceLabels[f].alpha() < 0;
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
            // (1') for the base: the rest of the base does not show a cut larger than a
            // quarter of b's own area (a chair leg leaves its small top under the seat).
            if (!d.manyToOne && !d.functional && !d.revealsGash && d.adjacentNotOverlapped.empty()) {
                d.exposedCutArea = exposedBaseCut(base, baseClosest, in.baseFaceSegments, b, animals);
                d.revealsBaseCut = d.exposedCutArea > 0.25 * segmentArea(in.base, in.baseFaceSegments, b);
            }
            d.removesSupport = removesSupport(in, k, a, b, floor, zones);
            d.removed = !d.manyToOne && !d.functional && !d.revealsGash && d.adjacentNotOverlapped.empty() && !d.revealsBaseCut &&
                        !d.removesSupport;
            decisions.push_back(d);
        }
    }
    return decisions;
}

/// The dual mesher's polygons, winding reversed to face outward (OpenVDB's faces inward).
/// Connected pieces of the base without the segments in `removed`, united with the
/// (carved) animals: what the result would be made of. Voxel-scale debris (a piece with
/// under 0.5 % of the narrow band, the share below which the design removes loose
/// fragments: DesignRequest::looseFragmentFraction) does not count.
std::size_t piecesOf(const FloatGrid& base, const Int32Grid& closest, const std::vector<int>& faceSegments,
                     const std::set<int>& removed, const std::vector<FloatGrid::Ptr>& animals,
                     const std::atomic<bool>* cancel) {
    FloatGrid::Ptr merged = base.deepCopy();
    if (!removed.empty())
        carve(merged, [&](const Vec3&, const openvdb::Coord& ijk) { return removed.count(segmentAt(closest, faceSegments, ijk)) > 0; },
              cancel);
    for (const FloatGrid::Ptr& animal : animals) openvdb::tools::csgUnion(*merged, *animal->deepCopy());
    std::vector<FloatGrid::Ptr> pieces;
    openvdb::tools::segmentSDF(*merged, pieces);
    openvdb::Index64 total = 0;
    for (const FloatGrid::Ptr& p : pieces) total += p->activeVoxelCount();
    return static_cast<std::size_t>(std::count_if(pieces.begin(), pieces.end(), [&](const FloatGrid::Ptr& p) {
        return static_cast<double>(p->activeVoxelCount()) >= 0.005 * static_cast<double>(total);
    }));
}

/// Section 7.3 expects a contiguous result: an automatic removal that would cut it into
/// more pieces than the base kept whole gives is not made (RemovalDecision::disconnects).
/// The decisions are taken in order, each with the removals kept before it.
void keepTheResultInOnePiece(std::vector<RemovalDecision>& decisions, const std::set<int>& requested, const FloatGrid& base,
                             const Int32Grid& closest, const std::vector<int>& faceSegments,
                             const std::vector<FloatGrid::Ptr>& animals, const std::atomic<bool>* cancel) {
    if (std::none_of(decisions.begin(), decisions.end(), [](const RemovalDecision& d) { return d.removed; })) return;
    std::set<int> kept = requested;
    const std::size_t whole = piecesOf(base, closest, faceSegments, kept, animals, cancel);
    for (RemovalDecision& d : decisions) {
        if (!d.removed) continue;
        std::set<int> trial = kept;
        trial.insert(d.baseSegment);
        if (piecesOf(base, closest, faceSegments, trial, animals, cancel) > whole) {
            d.removed = false;
            d.disconnects = true;
        } else {
            kept = std::move(trial);
        }
    }
}

QuadMesh toQuadMesh(const FloatGrid& grid) {
    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> tris;
    std::vector<openvdb::Vec4I> quads;
    openvdb::tools::volumeToMesh(grid, points, tris, quads, 0.0, 0.0, true);
    QuadMesh m;
    m.vertices.reserve(points.size());
    for (const auto& p : points) m.vertices.emplace_back(p.x(), p.y(), p.z());
    for (const auto& t : tris) m.triangles.emplace_back(t[2], t[1], t[0]);
    for (const auto& q : quads) m.quads.emplace_back(q[3], q[2], q[1], q[0]);
    return m;
}

/// Voxels removed from a shape, grown by `voxels`: its own surface this close to a cut or
/// a removal is not the input's any more.
openvdb::MaskGrid::Ptr nearRemoved(const std::vector<openvdb::Coord>& removed, int voxels) {
    auto mask = openvdb::MaskGrid::create(false);
    auto acc = mask->getAccessor();
    for (const openvdb::Coord& c : removed) acc.setValueOn(c);
    if (!removed.empty() && voxels > 0)
        openvdb::tools::dilateActiveValues(mask->tree(), voxels, openvdb::tools::NN_FACE_EDGE_VERTEX,
                                           openvdb::tools::IGNORE_TILES);
    return mask;
}

/// Which input each vertex of the union lies on (shape 0 the base, k the animal k-1), and
/// how far it may be snapped there: fully beyond `snapVoxels` from every other shape,
/// fading to nothing `snapFadeVoxels` closer (the seam keeps its smoothing), and not at
/// all within two voxels of the shape's own cuts and removals.
void assignSurfaces(const QuadMesh& mesh, const std::vector<FloatGrid::ConstPtr>& shapes,
                    const std::vector<openvdb::MaskGrid::Ptr>& removed, const MergeOptions& options, double voxel,
                    std::vector<int>& surface, std::vector<double>& weight) {
    surface.assign(mesh.vertices.size(), -1);
    weight.assign(mesh.vertices.size(), 0.0);
    const auto& xform = shapes.front()->transform();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.vertices.size(), 1024), [&](const auto& range) {
        std::vector<openvdb::tools::GridSampler<FloatGrid::ConstAccessor, openvdb::tools::BoxSampler>> samplers;
        std::vector<FloatGrid::ConstAccessor> accessors;
        samplers.reserve(shapes.size());
        accessors.reserve(shapes.size());
        for (const auto& g : shapes) accessors.push_back(g->getConstAccessor());
        for (std::size_t k = 0; k < shapes.size(); ++k) samplers.emplace_back(accessors[k], xform);
        std::vector<openvdb::MaskGrid::ConstAccessor> cuts;
        for (const auto& m : removed) cuts.push_back(m->getConstAccessor());
        for (std::size_t v = range.begin(); v != range.end(); ++v) {
            const Vec3& p = mesh.vertices[v];
            const openvdb::Vec3d w(p.x(), p.y(), p.z());
            int owner = -1;
            double own = INFINITY, other = INFINITY;
            for (std::size_t k = 0; k < shapes.size(); ++k) {
                const double d = std::abs(samplers[k].wsSample(w));
                if (d < own) {
                    other = std::min(other, own);
                    own = d, owner = static_cast<int>(k);
                } else {
                    other = std::min(other, d);
                }
            }
            if (cuts[owner].isValueOn(xform.worldToIndexNodeCentered(w))) continue;
            const double fade = std::max(options.snapFadeVoxels, 1e-9);
            const double t = std::clamp((other / voxel - (options.snapVoxels - fade)) / fade, 0.0, 1.0);
            if (t <= 0) continue;
            surface[v] = owner;
            weight[v] = t;
        }
    });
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
    ZoneField zones(in.base, effectiveBaseLabels(in));
    std::vector<FloatGrid::Ptr> animals;
    std::vector<Int32Grid::Ptr> animalClosest;
    std::vector<std::vector<openvdb::Coord>> cuts;
    std::vector<openvdb::MaskGrid::Ptr> nearCuts;  // per shape, base first: where it is not the input
    for (std::size_t a = 0; a < in.animals.size(); ++a) {
        report(0.2 + 0.3 * a / in.animals.size(), "animal to volume");
        animalClosest.push_back(Int32Grid::create(-1));
        FloatGrid::Ptr animal = toLevelSet(in.animals[a], *xform, in.automaticRemovals ? animalClosest.back().get() : nullptr);
        animal->tree().voxelizeActiveTiles();  // so the zone pass sees the deep interior too
        std::vector<openvdb::Coord> removed;
        result.stats.restrictedAnimalVoxels += carve(
            animal, [&](const Vec3& p, const openvdb::Coord&) { return zones.zone(p) < 0; }, cancel, &removed);
        cuts.push_back(in.automaticRemovals ? cutSurface(*animal, removed) : std::vector<openvdb::Coord>{});
        nearCuts.push_back(nearRemoved(removed, kNearCutVoxels));
        animals.push_back(animal);
    }

    std::set<int> removedSegments(in.removeBaseSegments.begin(), in.removeBaseSegments.end());
    if (in.automaticRemovals) {
        report(0.5, "removal decisions");
        result.stats.removals = decideRemovals(in, *base, *closest, animals, animalClosest, cuts, zones);
        keepTheResultInOnePiece(result.stats.removals, removedSegments, *base, *closest, in.baseFaceSegments, animals, cancel);
        for (const RemovalDecision& d : result.stats.removals)
            if (d.removed) removedSegments.insert(d.baseSegment);
    }
    result.stats.removedBaseSegments.assign(removedSegments.begin(), removedSegments.end());
    std::vector<openvdb::Coord> removedBase;
    if (!removedSegments.empty()) {
        report(0.55, "base removals");
        result.stats.removedBaseVoxels = carve(base, [&](const Vec3&, const openvdb::Coord& ijk) {
            return removedSegments.count(segmentAt(*closest, in.baseFaceSegments, ijk)) > 0;
        }, cancel, &removedBase);
    }
    nearCuts.insert(nearCuts.begin(), nearRemoved(removedBase, kNearCutVoxels));

    FloatGrid::Ptr merged = base->deepCopy();
    FloatGrid::Ptr animalsUnion;
    for (FloatGrid::Ptr& animal : animals) {
        if (!animalsUnion) animalsUnion = animal->deepCopy();
        else openvdb::tools::csgUnion(*animalsUnion, *animal->deepCopy());
        openvdb::tools::csgUnion(*merged, *animal->deepCopy());  // the animal's own grid is needed for snapping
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
    report(0.8, "meshing");
    const QuadMesh meshed = toQuadMesh(*merged);
    if (!options.snapToInputs || meshed.vertices.empty()) {
        result.mesh = triangulate(meshed);
    } else {
        // Away from the seam the result is the inputs themselves (issue 14, point 8).
        report(0.85, "snapping to the inputs");
        std::vector<FloatGrid::ConstPtr> shapes{base};
        for (const FloatGrid::Ptr& a : animals) shapes.push_back(a);

        std::vector<int> surface;
        std::vector<double> weight;
        assignSurfaces(meshed, shapes, nearCuts, options, voxel, surface, weight);
        checkCancel(cancel);
        std::vector<MeshQuery> queries;
        queries.emplace_back(in.base);
        for (const TriangleMesh& a : in.animals) queries.emplace_back(a);
        std::vector<const MeshQuery*> surfaces;
        for (const MeshQuery& q : queries) surfaces.push_back(&q);
        SnapOptions snap;
        snap.voxelSize = voxel;
        snap.unionDistance = [&merged](const Vec3& p) {
            // Through the tree, not an accessor: called from many threads.
            const openvdb::Vec3d ijk = merged->transform().worldToIndex(openvdb::Vec3d(p.x(), p.y(), p.z()));
            return static_cast<double>(openvdb::tools::BoxSampler::sample(merged->tree(), ijk));
        };
        result.mesh = snapToSurfaces(meshed, surfaces, surface, weight, snap, &result.stats.snap);
    }
    result.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report(1.0, "done");
    return result;
}

std::vector<VdrLabel> effectiveBaseLabels(const MergeInputs& in) {
    if (in.correspondences.empty() || in.baseFaceSegments.size() != in.baseFaceLabels.size()) return in.baseFaceLabels;
    const ZoneField zones(in.base, in.baseFaceLabels);
    std::vector<int> replaced;
    for (std::size_t k = 0; k < in.animals.size() && k < in.correspondences.size(); ++k) {
        if (k >= in.animalFaceSegments.size() || in.correspondences[k].empty()) continue;
        ZoneQueryResult q;
        zones.evaluate(in.animals[k].vertices, q);
        const std::vector<int> segments =
            vertexSegments(in.animals[k].vertices.size(), in.animals[k].faces, in.animalFaceSegments[k]);
        const std::vector<int> r = replacedBaseSegments(
            {in.animals[k].vertices, segments, q, in.base.vertices, in.base.faces, in.baseFaceSegments, in.baseFaceLabels},
            in.correspondences[k]);
        replaced.insert(replaced.end(), r.begin(), r.end());
    }
    return labelsWithReplacedSegments(in.baseFaceLabels, in.baseFaceSegments, replaced);
}

}  // namespace zm
