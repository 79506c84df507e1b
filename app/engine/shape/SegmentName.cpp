#include "shape/SegmentName.h"

namespace zm {

std::string segmentName(const Shape& shape, int id) {
    const auto it = shape.annotations.segments.find(id);
    return it == shape.annotations.segments.end() || it->second.name.empty() ? "segment " + std::to_string(id) : it->second.name;
}

}  // namespace zm
