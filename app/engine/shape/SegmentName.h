#pragma once
// How reports name a segment of a shape.
#include "shape/Shape.h"

#include <string>

namespace zm {

/// The annotated name of segment `id` of `shape`, or "segment ID" when it has none.
std::string segmentName(const Shape& shape, int id);

}  // namespace zm
