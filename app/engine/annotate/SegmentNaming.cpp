// Segment names from skeleton topology and upright position (see the header).
#include "annotate/SegmentNaming.h"

#include "annotate/ReflectiveSymmetry.h"
#include "annotate/SkeletonEnds.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>

namespace zm {
namespace {

struct Frame {
    Vec3 up, forward, left;  ///< forward may still be flipped by the head
    double h0 = 0, H = 1, length = 1;
};

struct SegmentStats {
    double area = 0, upArea = 0;
    Vec3 centroid = Vec3::Zero();
    double minH = std::numeric_limits<double>::infinity(), maxH = -std::numeric_limits<double>::infinity();
    Eigen::AlignedBox3d box;
};

Frame uprightFrame(const TriangleMesh& mesh, const UpAxis& up) {
    Frame fr;
    fr.up = up.vector();
    const int a0 = (up.axis + 1) % 3, a1 = (up.axis + 2) % 3;
    const std::array<double, 3> asym = axisPlaneAsymmetry(mesh, 1500);
    const int lr = asym[a0] <= asym[a1] ? a0 : a1;  // the mirror normal among the horizontals
    const int fw = lr == a0 ? a1 : a0;
    fr.forward = Vec3::Unit(fw);
    fr.left = fr.up.cross(fr.forward);
    double h0 = std::numeric_limits<double>::infinity(), h1 = -h0;
    for (const Vec3& p : mesh.vertices) h0 = std::min(h0, p.dot(fr.up)), h1 = std::max(h1, p.dot(fr.up));
    fr.h0 = h0;
    fr.H = std::max(h1 - h0, 1e-12);
    fr.length = std::max(mesh.bounds().sizes()[fw], 1e-12);
    return fr;
}

std::map<int, SegmentStats> segmentStats(const TriangleMesh& mesh, const std::vector<int>& seg, const Frame& fr) {
    std::map<int, SegmentStats> out;
    for (int f = 0; f < mesh.faceCount(); ++f) {
        SegmentStats& s = out[seg[f]];
        const double a = mesh.faceArea(f);
        s.area += a;
        s.centroid += a * mesh.faceCentroid(f);
        if (a > 0 && mesh.faceNormal(f).dot(fr.up) > 0.7) s.upArea += a;
        for (int k = 0; k < 3; ++k) {
            const Vec3& p = mesh.vertices[mesh.faces[f][k]];
            const double h = (p.dot(fr.up) - fr.h0) / fr.H;
            s.minH = std::min(s.minH, h), s.maxH = std::max(s.maxH, h);
            s.box.extend(p);
        }
    }
    for (auto& [id, s] : out)
        if (s.area > 0) s.centroid /= s.area;
    return out;
}

double heightOf(const Vec3& p, const Frame& fr) { return (p.dot(fr.up) - fr.h0) / fr.H; }

std::string legName(const Vec3& rel, const Frame& fr, bool frontBack) {
    const std::string side = rel.dot(fr.left) >= 0 ? "left" : "right";
    if (!frontBack) return "leg-" + side;
    return std::string("leg-") + (rel.dot(fr.forward) >= 0 ? "front-" : "back-") + side;
}

// The legs' names from where each lies relative to the body (`rel`). Left and right are
// decided within a front (or back) pair of legs: of two legs on one end, the one further left
// is the left leg, whatever their signs. A walking animal's two front feet can both lie right
// of the body's centroid (benchmark horse 387: all four legs were named "-right"), and the
// absolute sign then names both the same; their order across the body does not change.
std::map<int, std::string> legNames(const std::map<int, Vec3>& rel, const Frame& fr, bool frontBack) {
    std::map<int, std::string> names;
    std::map<std::string, std::vector<int>> ends;  // "leg-front-", "leg-back-" or "leg-"
    for (const auto& [id, r] : rel) {
        names[id] = legName(r, fr, frontBack);
        ends[names[id].substr(0, names[id].rfind('-') + 1)].push_back(id);
    }
    for (const auto& [prefix, ids] : ends) {
        if (ids.size() != 2) continue;
        const bool firstLeft = rel.at(ids[0]).dot(fr.left) >= rel.at(ids[1]).dot(fr.left);
        names[ids[0]] = prefix + (firstLeft ? "left" : "right");
        names[ids[1]] = prefix + (firstLeft ? "right" : "left");
    }
    return names;
}

double pointSegmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 d = b - a;
    const double L2 = d.squaredNorm();
    const double t = L2 > 0 ? std::clamp((p - a).dot(d) / L2, 0.0, 1.0) : 0.0;
    return (a + t * d - p).norm();
}

/// Unique names: the largest segment keeps the plain name, the others get -2, -3 by area.
void makeUnique(SegmentNames& out, const std::map<int, SegmentStats>& stats) {
    std::map<std::string, std::vector<int>> byName;
    for (const auto& [id, n] : out.names) byName[n].push_back(id);
    for (auto& [name, ids] : byName) {
        if (ids.size() < 2) continue;
        std::sort(ids.begin(), ids.end(), [&](int a, int b) {
            return stats.at(a).area > stats.at(b).area;
        });
        for (std::size_t k = 1; k < ids.size(); ++k) out.names[ids[k]] = name + "-" + std::to_string(k + 1);
    }
}

void nameAnimalBySkeleton(const TriangleMesh& mesh, const std::vector<int>& seg, const Skeleton& sk, Frame& fr,
                          const std::map<int, SegmentStats>& stats, const Vec3& centre, const std::string& category,
                          SegmentNames& out) {
    const int J = sk.jointCount(), B = sk.boneCount();
    std::vector<int> parentBone(J, -1);
    std::vector<std::vector<int>> childBones(J);
    for (int b = 0; b < B; ++b) parentBone[sk.bones[b].child] = b, childBones[sk.bones[b].parent].push_back(b);
    int root = 0;
    for (int j = 0; j < J; ++j)
        if (parentBone[j] < 0 && !childBones[j].empty()) { root = j; break; }
    const Vec3 rootPos = sk.joints[root];
    // Ends below each bone.
    std::vector<std::set<int>> endsBelow(B);
    std::function<std::set<int>(int)> collect = [&](int b) -> std::set<int> {
        std::set<int> e;
        const int c = sk.bones[b].child;
        if (childBones[c].empty()) e.insert(c);
        for (int cb : childBones[c]) {
            const std::set<int> sub = collect(cb);
            e.insert(sub.begin(), sub.end());
        }
        return endsBelow[b] = e;
    };
    for (int b : childBones[root]) collect(b);
    // Faces → nearest bone; segment → majority bone (by area); branch area per end.
    std::vector<int> faceBone(mesh.faceCount(), 0);
    std::map<int, std::map<int, double>> segBoneArea;
    std::map<int, double> endArea;
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Vec3 c = mesh.faceCentroid(f);
        double best = std::numeric_limits<double>::infinity();
        for (int b = 0; b < B; ++b) {
            const double d = pointSegmentDistance(c, sk.joints[sk.bones[b].parent], sk.joints[sk.bones[b].child]);
            if (d < best) best = d, faceBone[f] = b;
        }
        const double a = mesh.faceArea(f);
        segBoneArea[seg[f]][faceBone[f]] += a;
        if (endsBelow[faceBone[f]].size() == 1) endArea[*endsBelow[faceBone[f]].begin()] += a;
    }
    // Classify the ends.
    const std::vector<int> ends = skeletonEndJoints(sk);
    std::map<int, std::string> endName;
    std::vector<int> legs, others;
    for (int e : ends) {
        if (e == root) continue;
        (heightOf(sk.joints[e], fr) < 0.2 ? legs : others).push_back(e);
    }
    int head = -1;
    for (int e : others)
        if (head < 0 || endArea[e] > endArea[head]) head = e;
    if (head >= 0) {
        const double d = (sk.joints[head] - rootPos).dot(fr.forward);
        if (d < 0) fr.forward = -fr.forward, fr.left = -fr.left;
        endName[head] = "head";
    }
    int tail = -1;
    double tailReach = 0.15 * fr.length;
    for (int e : others) {
        if (e == head) continue;
        const double behind = -(sk.joints[e] - centre).dot(fr.forward);
        if (behind > tailReach) tailReach = behind, tail = e;
    }
    if (tail >= 0) endName[tail] = "tail";
    const std::string armWord = category == "bird" ? "wing" : "arm";
    for (int e : others) {
        if (endName.count(e)) continue;
        const Vec3 rel = sk.joints[e] - rootPos;
        if (std::abs(rel.dot(fr.left)) > std::abs(rel.dot(fr.forward)))
            endName[e] = armWord + (rel.dot(fr.left) >= 0 ? "-left" : "-right");
        else
            endName[e] = head >= 0 && (sk.joints[e] - sk.joints[head]).norm() < rel.norm() ? "head" : "appendage";
    }
    // Legs are placed relative to the surface centroid (the root joint, a branch point, is
    // often at the shoulders or the hips).
    std::map<int, Vec3> legEnds;
    for (int e : legs) legEnds[e] = sk.joints[e] - centre;
    for (const auto& [e, n] : legNames(legEnds, fr, legs.size() >= 4 && head >= 0)) endName[e] = n;
    // Segments.
    std::map<int, double> headEndDistance;  // head-branch segments: distance to the head end
    for (const auto& [id, areas] : segBoneArea) {
        int bone = areas.begin()->first;
        for (const auto& [b, a] : areas)
            if (a > areas.at(bone)) bone = b;
        const std::set<int>& below = endsBelow[bone];
        std::set<std::string> words;
        for (int e : below) words.insert(roleWord(endName.count(e) ? endName[e] : "appendage"));
        std::string name;
        if (below.size() == 1) name = endName.count(*below.begin()) ? endName[*below.begin()] : "appendage";
        else if (words.size() == 1 && *words.begin() == "head") name = "head";
        else if (words.size() == 1 && *words.begin() == "leg") {
            // One leg that ends in several tips (toes, a split hoof) keeps its name; a bone
            // above two different legs is the hips or shoulders — body, not a leg (the
            // benchmark horse's human body segment was called "leg-back-left").
            std::set<std::string> distinct;
            for (int e : below) distinct.insert(endName.count(e) ? endName[e] : "leg");
            name = distinct.size() == 1 ? *distinct.begin() : "torso";
        } else name = "torso";
        if (roleWord(name) == "head" && head >= 0) headEndDistance[id] = (stats.at(id).centroid - sk.joints[head]).norm();
        out.names[id] = name;
    }
    // Of the head branch, the segment nearest the head end is the head, the others the neck.
    if (!headEndDistance.empty()) {
        int nearest = headEndDistance.begin()->first;
        for (const auto& [id, d] : headEndDistance)
            if (d < headEndDistance[nearest]) nearest = id;
        for (const auto& [id, d] : headEndDistance)
            if (id != nearest && out.names[id] == "head") out.names[id] = "neck";
        out.headSegment = nearest;
    }
    // The torso: where the branches meet; when every segment fell on one branch, the
    // largest segment that is not a leg or the head.
    if (std::none_of(out.names.begin(), out.names.end(), [](const auto& n) { return n.second == "torso"; })) {
        int torso = -1;
        for (const auto& [id, s] : stats)
            if (id != out.headSegment && roleWord(out.names[id]) != "leg" && (torso < 0 || s.area > stats.at(torso).area)) torso = id;
        if (torso >= 0) out.names[torso] = "torso";
    }
    out.method = "skeleton";
}

void nameAnimalByPosition(const std::map<int, SegmentStats>& stats, Frame& fr, SegmentNames& out) {
    int torso = stats.begin()->first;
    for (const auto& [id, s] : stats)
        if (s.area > stats.at(torso).area) torso = id;
    const SegmentStats& t = stats.at(torso);
    const double torsoH = heightOf(t.centroid, fr);
    std::vector<int> legs, rest;
    for (const auto& [id, s] : stats) {
        if (id == torso) continue;
        (s.minH < 0.1 && heightOf(s.centroid, fr) < torsoH ? legs : rest).push_back(id);
    }
    int head = -1;
    double best = 0;
    for (int id : rest) {
        const double reach = std::abs((stats.at(id).centroid - t.centroid).dot(fr.forward)) * stats.at(id).area;
        if (reach > best) best = reach, head = id;
    }
    out.names[torso] = "torso";
    if (head >= 0) {
        if ((stats.at(head).centroid - t.centroid).dot(fr.forward) < 0) fr.forward = -fr.forward, fr.left = -fr.left;
        out.names[head] = "head";
        out.headSegment = head;
    }
    std::map<int, Vec3> legPlaces;
    for (int id : legs) legPlaces[id] = stats.at(id).centroid - t.centroid;
    for (const auto& [id, n] : legNames(legPlaces, fr, legs.size() >= 4 && head >= 0)) out.names[id] = n;
    for (int id : rest)
        if (id != head) {
            const double d = (stats.at(id).centroid - t.centroid).dot(fr.forward);
            out.names[id] = d < -0.25 * fr.length ? "tail" : "part-" + std::to_string(id);
        }
    out.method = "position";
}

void nameBase(const std::map<int, SegmentStats>& stats, const Frame& fr, const Vec3& centre, const std::string& category,
              SegmentNames& out) {
    double total = 0;
    Eigen::AlignedBox3d all;
    for (const auto& [id, s] : stats) total += s.area, all.extend(s.box);
    const Vec3 size = all.sizes();
    const double footprint = std::max({size.dot(fr.forward.cwiseAbs()), size.dot(fr.left.cwiseAbs()), 1e-12});
    auto horizontalExtent = [&](const SegmentStats& s) {
        const Vec3 z = s.box.sizes();
        return std::max(z.dot(fr.forward.cwiseAbs()), z.dot(fr.left.cwiseAbs()));
    };
    auto radial = [&](const SegmentStats& s) {
        const Vec3 d = s.centroid - centre;
        return (d - d.dot(fr.up) * fr.up).norm() / (0.5 * footprint);
    };
    int largest = stats.begin()->first;
    for (const auto& [id, s] : stats)
        if (s.area > stats.at(largest).area) largest = id;
    std::vector<int> legs;
    for (const auto& [id, s] : stats)
        if (s.minH < 0.05 && horizontalExtent(s) < 0.4 * footprint && s.area < 0.3 * total) legs.push_back(id);
    // Top and seat: mostly facing up, a fair share of the area; a seat has a back above it
    // (every non-leg segment whose centroid is above the seat's top), a top has not.
    const bool seating = category == "chair" || category == "stool";
    auto isLeg = [&](int id) { return std::count(legs.begin(), legs.end(), id) > 0; };
    int seat = -1, top = -1;
    std::vector<int> back;
    for (const auto& [id, s] : stats) {
        if (s.upArea < 0.25 * s.area || s.area < 0.05 * total || isLeg(id)) continue;
        const double h = heightOf(s.centroid, fr);
        std::vector<int> above;
        double aboveArea = 0;
        for (const auto& [o, t] : stats)
            if (o != id && !isLeg(o) && heightOf(t.centroid, fr) > h + 0.1 && t.area > 0.01 * total)
                above.push_back(o), aboveArea += t.area;
        if (aboveArea > 0.05 * total && h > 0.15 && h < 0.75) {
            if (seat < 0 || s.upArea > stats.at(seat).upArea) seat = id, back = above;
        } else if (aboveArea <= 0.05 * total && (top < 0 || s.upArea > stats.at(top).upArea)) {
            top = id;
        }
    }
    for (const auto& [id, s] : stats) out.names[id] = "part-" + std::to_string(id);
    // Upper pieces of legs the segmentation cut in two: thin, low, beside the floor legs.
    if (!legs.empty())
        for (const auto& [id, s] : stats)
            if (!isLeg(id) && heightOf(s.centroid, fr) < 0.4 && horizontalExtent(s) < 0.25 * footprint && s.area < 0.1 * total)
                legs.push_back(id);
    for (int id : legs) {
        const Vec3 rel = stats.at(id).centroid - centre;
        out.names[id] = legs.size() >= 4 ? legName(rel, fr, true) : (legs.size() >= 2 ? legName(rel, fr, false) : "leg");
    }
    if (seat >= 0) {
        out.names[seat] = "seat";
        for (int b : back) out.names[b] = "back";
    } else if (top >= 0) {
        out.names[top] = seating ? "seat" : "top";
    }
    // A handle: a small part off the vertical axis, off the ground, beside a large body.
    const bool bodied = stats.at(largest).area > 0.35 * total && seat < 0 && top < 0;
    for (const auto& [id, s] : stats) {
        if (!bodied || id == largest || out.names[id].rfind("part-", 0) != 0) continue;
        if (s.minH > 0.1 && radial(s) > 0.6 && s.area < 0.15 * total) out.names[id] = "handle";
    }
    if (out.names[largest].rfind("part-", 0) == 0) out.names[largest] = "body";
    out.method = "position";
}

}  // namespace

std::string roleWord(const std::string& name) { return name.substr(0, name.find('-')); }

SegmentNames nameSegments(const TriangleMesh& mesh, const std::vector<int>& faceSegments, ShapeRole role, const UpAxis& up,
                          const Skeleton* skeleton, const std::string& category) {
    SegmentNames out;
    if (mesh.empty() || static_cast<int>(faceSegments.size()) != mesh.faceCount()) return out;
    Frame fr = uprightFrame(mesh, up);
    const std::map<int, SegmentStats> stats = segmentStats(mesh, faceSegments, fr);
    Vec3 centre = Vec3::Zero();
    double total = 0;
    for (const auto& [id, s] : stats) centre += s.area * s.centroid, total += s.area;
    if (total > 0) centre /= total;
    if (role == ShapeRole::Animal) {
        if (skeleton && skeleton->boneCount() >= 2)
            nameAnimalBySkeleton(mesh, faceSegments, *skeleton, fr, stats, centre, category, out);
        else
            nameAnimalByPosition(stats, fr, out);
    } else {
        nameBase(stats, fr, centre, category, out);
    }
    makeUnique(out, stats);
    for (const auto& [id, n] : out.names) out.roles[id] = roleWord(n);
    if (out.headSegment >= 0 && out.names[out.headSegment] != "head") out.headSegment = -1;
    return out;
}

}  // namespace zm
