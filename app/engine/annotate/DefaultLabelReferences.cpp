#include "annotate/DefaultLabelReferences.h"

#include "library/DefaultLibrary.h"

#include <algorithm>

namespace zm {

std::vector<Shape> defaultLabelReferences(const std::string& category) {
    std::vector<Shape> bases;
    for (const std::string& name : defaultLibraryNames())
        if (defaultLibraryRole(name) == ShapeRole::Base) bases.push_back(makeDefaultShape(name));
    const bool known = !category.empty() && std::any_of(bases.begin(), bases.end(), [&](const Shape& s) {
        return s.annotations.category == category;
    });
    if (!known) return bases;
    std::vector<Shape> same;
    for (Shape& s : bases)
        if (s.annotations.category == category) same.push_back(std::move(s));
    return same;
}

std::vector<const Shape*> shapePointers(const std::vector<Shape>& shapes) {
    std::vector<const Shape*> out;
    out.reserve(shapes.size());
    for (const Shape& s : shapes) out.push_back(&s);
    return out;
}

}  // namespace zm
