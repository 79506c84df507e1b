#pragma once
// Suggested VDR labels (paper Section 6.1) for a new base shape, transferred from labelled
// shapes of the same category (the default library, or any labelled folder) — the paper
// notes that labels could be transferred within a category (Kalogerakis et al. 2012); here
// the correspondence is by segment role (SegmentNaming.h: "seat", "leg", "top", ...)
// rather than by a learned per-face classifier.
//
// For every role word present in the references, the label of the references' segments
// of that role is taken by area vote, separately for the faces facing up (n·up > 0.7) and
// the others, so that a reference seat "Infinite Restricted on top, Infinite Free below"
// (library/RecipeHelpers.h topSegment) transfers as such: the segment gets the label of
// its up-facing reference faces and per-face overrides for the rest. Roles the references
// do not have keep the default label (free, ∞) and are listed in `unmatched`.
// A container's inside: references that have an "inside" role (the cavity) mark faces of
// the new shape facing the vertical axis from within the opening; not done here (the
// automatic segmentation does not separate the cavity) — listed as unmatched.
// Input: the target's mesh, segmentation, up axis and segment names; reference shapes
// (segmented, annotated, role base). Output: the labels written into `target`'s annotations.
#include "shape/Shape.h"

#include <map>
#include <string>
#include <vector>

namespace zm {

struct LabelTransferReport {
    int references = 0;
    std::vector<std::string> matched;    ///< role words that got a transferred label
    std::vector<std::string> unmatched;  ///< role words left at the default
    int faceOverrides = 0;
};

/// Writes segment VDR labels and face overrides into target.annotations (its segment
/// names must be set). `references` of another role or unsegmented are ignored.
LabelTransferReport transferLabels(Shape& target, const std::vector<const Shape*>& references);

/// Agreement of two labellings of the same mesh: the fraction of the surface area whose
/// effective VDR label (override, else segment label) is equal.
double labelAgreement(const Shape& a, const Shape& b);

/// The effective VDR label of face f (its override, else its segment's label).
VdrLabel effectiveLabel(const Shape& shape, int face);

}  // namespace zm
