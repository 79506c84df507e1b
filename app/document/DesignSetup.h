#pragma once
// The design set-up beyond the weights, part of the project document and file:
//  * further animals (several animals on one base, Fig. 19a): project shape ids, designed
//    in this order after the document's animal, each against the base the earlier ones
//    left;
//  * pose constraints (Section 9): animal handles the user dragged in the view, pinned at
//    their positions (base frame, the frame of the result's configuration). They hold in
//    "Refine from this pose" and in later runs of the same animal.
#include "geometry/TriangleMesh.h"

#include <QStringList>

#include <map>

namespace zm::doc {

struct DesignSetup {
    QStringList moreAnimals;        ///< shape ids, in design order
    std::map<int, zm::Vec3> pins;   ///< handle index → position

    bool operator==(const DesignSetup& o) const { return moreAnimals == o.moreAnimals && pins == o.pins; }
    bool operator!=(const DesignSetup& o) const { return !(*this == o); }
};

}  // namespace zm::doc
