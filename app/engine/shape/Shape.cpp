#include "shape/Shape.h"

#include <algorithm>

namespace zm {

std::vector<int> Shape::segmentIds() const {
    std::vector<int> ids = faceSegments;
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
}

VdrLabel Shape::faceLabel(int f) const {
    if (auto o = annotations.faceOverrides.find(f);
        o != annotations.faceOverrides.end() && o->second.vdr)
        return *o->second.vdr;
    if (f >= 0 && f < static_cast<int>(faceSegments.size())) {
        if (auto s = annotations.segments.find(faceSegments[f]); s != annotations.segments.end())
            return s->second.vdr;
    }
    return VdrLabel{};
}

bool Shape::faceSalient(int f) const {
    if (auto o = annotations.faceOverrides.find(f);
        o != annotations.faceOverrides.end() && o->second.salient)
        return *o->second.salient;
    if (f >= 0 && f < static_cast<int>(faceSegments.size())) {
        if (auto s = annotations.segments.find(faceSegments[f]); s != annotations.segments.end())
            return s->second.salient;
    }
    return false;
}

}  // namespace zm
