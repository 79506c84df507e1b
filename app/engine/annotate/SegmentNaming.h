#pragma once
// Names and roles for the segments of an automatically segmented shape, from the
// skeleton's topology and the segments' positions in the upright frame (issue 16), in the
// vocabulary of the default library (library/Default*.cpp), so that the correspondence
// report, the label editor and label transfer (LabelTransfer.h) can use them:
//
// Animals, with a skeleton (annotate/AnimalSkeleton.h): every face goes to its nearest
// bone; a bone's *branch* is the set of skeleton ends below it (SkeletonEnds.h). Ends in
// the lowest 20 % of the height are feet ("leg"); among the others the one whose branch
// carries the most surface is the head, the one farthest behind the root (the torso joint)
// on the opposite side is the tail, lateral ones are arms (wings for birds). The forward
// axis is the horizontal axis that is not the mirror normal (ReflectiveSymmetry.h),
// pointing from the root to the head; left = up × forward. A segment takes the name of
// its majority bone's branch: a single leg → "leg-front-left" (front/back only with four
// or more legs), "tail", "head" (the head branch's segments nearer the root: "neck"),
// several branches → "torso".
// Animals without a skeleton (open meshes): the largest segment is the torso, segments
// that reach the ground below it are legs, the segment farthest along the forward axis
// with the most area is the head.
// Bases: segments reaching the ground with a small horizontal extent are legs; a segment
// mostly facing up near the top with nothing above is the "top", one at mid height with a
// segment standing above it is the "seat" and that one the "back"; a small segment off the
// vertical axis that does not reach the ground is a "handle"; the largest remaining segment
// is the "body". Anything else keeps "part-K".
// Duplicate names get "-2", "-3" (the largest segment keeps the plain name).
// Input: a mesh, a face segmentation, the up axis, the role; optionally a skeleton and the
// category ("bird" names arms "wing"). Output: a name and a role word for every segment.
#include "geometry/TriangleMesh.h"
#include "shape/Annotations.h"
#include "shape/Skeleton.h"

#include <map>
#include <string>
#include <vector>

namespace zm {

struct SegmentNames {
    std::map<int, std::string> names;  ///< segment id → e.g. "leg-front-left"
    std::map<int, std::string> roles;  ///< segment id → e.g. "leg" (the name's first word)
    std::string method;                ///< "skeleton" or "position"
    int headSegment = -1;              ///< animals: the segment named "head" (-1: none found)
};

SegmentNames nameSegments(const TriangleMesh& mesh, const std::vector<int>& faceSegments, ShapeRole role, const UpAxis& up,
                          const Skeleton* skeleton = nullptr, const std::string& category = {});

/// The role word of a segment name: the text before the first '-' ("leg-front-left" → "leg").
std::string roleWord(const std::string& name);

}  // namespace zm
