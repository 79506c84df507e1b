#pragma once
// Automatic annotation of an imported mesh, so that it can join a library in minutes
// (paper Section 4 assumes segmented, upright, annotated input):
//
//  1. Upright: the given up axis, else the suggestion of UprightEstimate.h.
//  2. Segmentation: CGAL's Shape Diameter Function segmentation (CgalBackend.h), then
//     segments under minSegmentArea of the surface are merged into the neighbour they
//     share the longest boundary with (the SDF graph cut leaves slivers), and ids are
//     renumbered 0..k−1 by first face. On coarse meshes the graph cut can collapse the
//     whole surface into one segment (a 1.9k-face fish at λ = 0.26): when fewer than
//     minSegments remain, the same SDF is segmented again with half the smoothing, at
//     most smoothingRetries times (the report says which smoothing was used).
//  3. For animals: a skeleton from CGAL's mean curvature flow (SkeletonFromCurve.h) and
//     bone-heat skinning weights (BoneHeat.h), as the LBS deformer. The flow needs a
//     closed, manifold, single-component mesh: otherwise rigging is skipped with a
//     message saying why (the segmentation and upright are still produced).
//  4. Annotations: name, role, up, one SegmentInfo per segment, named from the skeleton
//     and the upright position (SegmentNaming.h: "leg-front-left", "seat", ...).
//     Suggestions, written into the annotations and listed in the report for the user to
//     accept or edit: animals get their head segment marked salient (the paper's
//     salience, Section 6.3, is usually the face; the head is found on the skeleton), or,
//     without a head, the segment of the highest mean mesh saliency (MeshSaliency.h);
//     bases get VDR labels transferred by segment role from `labelReferences`
//     (LabelTransfer.h; the CLI passes the default library's bases).
// For animals the skeleton is computed before the upright, whose legs cue uses its ends.
//
// Very large meshes (more than maxDirectFaces): steps 1–3 run on a decimated proxy of
// proxyFaces faces (proxy/MeshDecimation.h), and the segmentation and skinning weights
// are carried back to the full mesh through closest points (proxy/AttributeTransfer.h),
// so time and memory stay bounded (a 2 M-face mesh did not finish in 15 minutes before).
#include "annotate/BoneHeat.h"
#include "annotate/CgalBackend.h"
#include "annotate/LabelTransfer.h"
#include "annotate/SegmentNaming.h"
#include "annotate/SkeletonFromCurve.h"
#include "annotate/UprightEstimate.h"
#include "shape/Shape.h"

#include <atomic>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace zm {

struct AnnotateOptions {
    std::optional<ShapeRole> role;  ///< unset: the shape's annotations.role
    std::optional<UpAxis> up;       ///< unset: estimated
    bool segment = true;            ///< false: keep the shape's segmentation (then named and suggested if it has no names yet)
    bool rig = true;                ///< skeleton + weights for animals
    cgal::SdfOptions sdf;
    double minSegmentArea = 0.005;  ///< fraction of the surface area
    int minSegments = 2;            ///< fewer after merging: retry with half the smoothing
    int smoothingRetries = 3;
    SkeletonFromCurveOptions skeleton;
    int maxDirectFaces = 250000;  ///< above: annotate a decimated proxy (0: never)
    int proxyFaces = 100000;
    bool name = true;                      ///< name the segments (else "part-K")
    bool suggest = true;                   ///< salience (animals) and VDR labels (bases)
    /// Animals: mesh saliency per segment (MeshSaliency.h; a fraction of a second), reported,
    /// and the most salient segment suggested salient when no head was found.
    bool saliency = true;
    std::vector<const Shape*> labelReferences;  ///< labelled bases for label transfer (DefaultLabelReferences.h)
    /// Called before each step — "skeleton", "upright", "segmentation", "names", "weights" —
    /// with a rough fraction of the work done (segmentation is most of it), on the calling
    /// thread: the studio shows it while an import is annotated.
    std::function<void(const std::string& step, double fraction)> progress;
    /// Polled between the steps (CGAL's SDF and flow cannot be interrupted inside): once
    /// true, annotateShape throws CancelledError and `shape` is left part-annotated, so
    /// annotate a copy when a cancel must leave the original as it was.
    const std::atomic<bool>* cancel = nullptr;
};

struct AnnotateReport {
    UpAxis up;
    bool upEstimated = false;
    UprightEstimate upright;         ///< when estimated
    int sdfSegments = 0;             ///< before merging slivers
    int segments = 0;                ///< after
    double smoothing = 0;            ///< the graph-cut smoothing that was used
    bool sdfFlipped = false;         ///< the SDF was computed with the faces reversed (inward-facing mesh)
    bool rigged = false;
    std::string rigMessage;          ///< why rigging was skipped (empty when rigged or not asked)
    int joints = 0, bones = 0;
    double segmentSeconds = 0, skeletonSeconds = 0, weightsSeconds = 0;
    int proxyFaces = 0;              ///< faces of the proxy annotated instead of the mesh (0: none)
    double proxySeconds = 0;         ///< decimation + transfer back
    std::string namingMethod;        ///< "skeleton", "position" or empty (not named)
    std::vector<std::string> salientSuggested;  ///< names of segments suggested salient
    bool salientByMeshSaliency = false;  ///< chosen by mesh saliency (no head found), not as the head
    std::map<int, double> segmentSaliency;  ///< animals: area-weighted mean mesh saliency per segment, 0..1
    LabelTransferReport labels;      ///< bases: the transferred VDR labels
    std::vector<std::string> messages;
};

/// Annotates `shape` in place (faceSegments, annotations). Throws InputError for a mesh
/// without faces or area.
AnnotateReport annotateShape(Shape& shape, const AnnotateOptions& options = {});

/// Merges segments smaller than `minArea` (fraction of the total) into their
/// longest-contact neighbour; returns the renumbered segmentation (0..k−1 by first face).
std::vector<int> mergeSmallSegments(const TriangleMesh& mesh, const std::vector<int>& faceSegments, double minArea);

}  // namespace zm
