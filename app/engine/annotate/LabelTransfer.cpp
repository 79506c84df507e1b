// VDR labels transferred by segment role from labelled shapes of the category (see the header).
#include "annotate/LabelTransfer.h"

#include "annotate/SegmentNaming.h"

#include <algorithm>
#include <cmath>

namespace zm {
namespace {

struct LabelKey {
    VdrLabel label;
    bool operator<(const LabelKey& o) const {
        if (label.zone != o.label.zone) return label.zone < o.label.zone;
        return label.distance < o.label.distance;
    }
};
using Votes = std::map<LabelKey, double>;

VdrLabel winner(const Votes& v) {
    VdrLabel best;
    double most = -1;
    for (const auto& [k, a] : v)
        if (a > most) most = a, best = k.label;
    return best;
}

bool facesUp(const TriangleMesh& m, int f, const Vec3& up) {
    const Vec3 n = m.faceNormalScaled(f);
    const double len = n.norm();
    return len > 0 && n.dot(up) > 0.7 * len;
}

}  // namespace

VdrLabel effectiveLabel(const Shape& shape, int face) {
    const auto& a = shape.annotations;
    if (const auto o = a.faceOverrides.find(face); o != a.faceOverrides.end() && o->second.vdr) return *o->second.vdr;
    if (face < static_cast<int>(shape.faceSegments.size()))
        if (const auto s = a.segments.find(shape.faceSegments[face]); s != a.segments.end()) return s->second.vdr;
    return VdrLabel{};
}

LabelTransferReport transferLabels(Shape& target, const std::vector<const Shape*>& references) {
    LabelTransferReport r;
    std::map<std::string, Votes> upVotes, otherVotes;
    for (const Shape* ref : references) {
        if (!ref || ref->annotations.role != ShapeRole::Base || !ref->segmented()) continue;
        ++r.references;
        const Vec3 up = ref->annotations.up.vector();
        for (int f = 0; f < ref->mesh.faceCount(); ++f) {
            const auto s = ref->annotations.segments.find(ref->faceSegments[f]);
            if (s == ref->annotations.segments.end()) continue;
            const std::string role = roleWord(s->second.name);
            (facesUp(ref->mesh, f, up) ? upVotes : otherVotes)[role][{effectiveLabel(*ref, f)}] += ref->mesh.faceArea(f);
        }
    }
    auto& a = target.annotations;
    const Vec3 up = a.up.vector();
    std::map<int, std::pair<VdrLabel, VdrLabel>> perSegment;  // (up-facing, other)
    for (auto& [id, info] : a.segments) {
        const std::string role = roleWord(info.name);
        const bool hasUp = upVotes.count(role), hasOther = otherVotes.count(role);
        if (!hasUp && !hasOther) {
            if (std::find(r.unmatched.begin(), r.unmatched.end(), role) == r.unmatched.end()) r.unmatched.push_back(role);
            info.vdr = VdrLabel{};
            continue;
        }
        if (std::find(r.matched.begin(), r.matched.end(), role) == r.matched.end()) r.matched.push_back(role);
        const VdrLabel u = winner(hasUp ? upVotes[role] : otherVotes[role]);
        const VdrLabel o = winner(hasOther ? otherVotes[role] : upVotes[role]);
        perSegment[id] = {u, o};
        info.vdr = u;
    }
    a.faceOverrides.clear();
    for (int f = 0; f < target.mesh.faceCount(); ++f) {
        const auto it = perSegment.find(target.faceSegments[f]);
        if (it == perSegment.end() || it->second.first == it->second.second || facesUp(target.mesh, f, up)) continue;
        a.faceOverrides[f].vdr = it->second.second;
        ++r.faceOverrides;
    }
    return r;
}

double labelAgreement(const Shape& a, const Shape& b) {
    double same = 0, total = 0;
    const int n = std::min(a.mesh.faceCount(), b.mesh.faceCount());
    for (int f = 0; f < n; ++f) {
        const double area = a.mesh.faceArea(f);
        total += area;
        if (effectiveLabel(a, f) == effectiveLabel(b, f)) same += area;
    }
    return total > 0 ? same / total : 0.0;
}

}  // namespace zm
