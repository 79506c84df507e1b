#pragma once
// The labelled shapes label transfer (LabelTransfer.h) starts from when a new base is
// annotated without a labelled folder of its own: the default library's bases of the
// shape's category, or all of them when the category is empty or no default base has it
// (a lamp is then labelled from chairs, tables, mugs ... by segment role).
//
// One function so that `zoomorph annotate`, the studio's Import mesh and the tests choose
// the same references (they had drifted into copies before).
#include "shape/Shape.h"

#include <string>
#include <vector>

namespace zm {

/// The references, owned; pass pointers to them in AnnotateOptions::labelReferences.
std::vector<Shape> defaultLabelReferences(const std::string& category);

/// Pointers to `shapes` (what AnnotateOptions::labelReferences takes).
std::vector<const Shape*> shapePointers(const std::vector<Shape>& shapes);

}  // namespace zm
