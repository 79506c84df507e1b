#pragma once
// The LBS skeleton of an animal mesh, from CGAL's mean curvature flow curve skeleton
// (Tagliasacchi et al. 2012, CgalBackend.h) turned into joints and bones
// (SkeletonFromCurve.h). Shared by the rigging of AutoAnnotate, the upright's legs cue
// (UprightEstimate.h) and segment naming (SegmentNaming.h).
// Precondition of the flow: a closed, manifold, single-component mesh. Otherwise no
// skeleton is returned and `whyNot` says what is wrong (components, boundary edges,
// non-manifold elements); a failing flow is reported the same way.
#include "annotate/SkeletonFromCurve.h"
#include "shape/Skeleton.h"

#include <optional>
#include <string>
#include <vector>

namespace zm {

std::optional<Skeleton> animalSkeleton(const TriangleMesh& mesh, const SkeletonFromCurveOptions& options = {},
                                       std::string* whyNot = nullptr);

/// The end points of animalSkeleton(mesh) (empty when there is none).
std::vector<Vec3> skeletonEndsForUpright(const TriangleMesh& mesh);

}  // namespace zm
