#pragma once
// The removals and the volumetric merge of paper Section 7.3, with OpenVDB level sets.
//
//  1. Base and animal(s) become level sets at voxel size `voxelSize` (interior filled).
//  2. Animal removals: Eq. (1) is evaluated at the centre of every animal voxel that is
//     inside (or within one voxel of) the animal, against the deformed base; restricted
//     voxels are turned outside, and the level set is rebuilt. The cut is therefore
//     accurate to a voxel, not just at mesh vertices.
//  3. Automatic base removals (Section 7.3), when `automaticRemovals` is set: a base
//     segment b is removed when all three conditions hold —
//       (1) no gash is revealed: no voxel of the animal's cut surface (a carved voxel
//           next to a kept interior animal voxel) lies inside b or within 1.5 voxels
//           of its surface (b hides it);
//       (2) the correspondence pairs b with an animal segment a;
//       (3) a overlaps every base segment adjacent to b: some vertex of a lies inside the
//           base with its closest base face in that segment, or some vertex of that
//           segment lies inside the animal with its closest animal face in a;
//       and, beyond the paper, condition 1 read for the base: the cut that removing b
//       leaves in the rest of the base (the voxel boundary between b and its neighbours)
//       is hidden by the animal but for at most a quarter of b's area. Without it the
//       default vase + bird removed the vase's outer "body" and showed the voxel boundary
//       to its "inside" as the whole vase. Nor is a segment with a restricted label
//       removed (RemovalDecision::functional): a stool's seat paired with a dog's torso
//       was removed with its sitting space. Nor is a segment that carries the design on
//       the floor replaced by an animal segment that does not reach it
//       (RemovalDecision::removesSupport): the default chair + dog removed the chair's
//       back legs for the dog's shorter front legs and the result tipped backwards
//       (margin -0.24 of the footprint; issue 14, session 7).
//     Animal removals use effectiveBaseLabels(): paired Finite Free parts that the
//     animal really replaces lose their finite shells (vdr/ReplacedSegments.h).
//     Every decision and its reasons are reported (MergeStats::removals).
//     Then base removals (automatic and the user's): every interior base voxel whose
//     closest base face belongs to a removed segment is turned outside.
//  4. Union (csgUnion), then `smoothingIterations` of mean-curvature flow limited to the
//     seam: voxels within `seamWidthVoxels` of both the base and an animal surface.
//  5. volumeToMesh (adaptivity 0), winding reversed to face outward.
//  6. Away from the seam the result is put back onto the inputs (merge/SurfaceSnapping.h):
//     a vertex goes onto the closest point of the shape it lies on (base or animal), and
//     onto crisp edges and corners, when it is farther than `snapVoxels` from every other
//     shape (the seam's smoothing reaches `seamWidthVoxels`) and two voxels from its
//     shape's own cuts and removals; the snap fades out over `snapFadeVoxels` towards the
//     seam, which keeps the smoothed voxel surface.
//     Folding snaps are refused. Then the quads are split.
//
// Memory: the voxel count is estimated first and a size that would not fit in
// `maxVoxels` is refused (UsageError) before anything is allocated.
#include "geometry/TriangleMesh.h"
#include "merge/SurfaceSnapping.h"
#include "shape/Annotations.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace zm {

struct MergeInputs {
    TriangleMesh base;                   ///< deformed base, closed and outward
    std::vector<int> baseFaceSegments;   ///< per base face (for removals)
    std::vector<VdrLabel> baseFaceLabels;///< per base face (Eq. 1)
    std::vector<TriangleMesh> animals;   ///< deformed animals, closed and outward
    std::vector<int> removeBaseSegments; ///< segment ids of the base to remove (the user's)
    /// Per animal: face segments and the correspondence (animal id, base id) — needed for
    /// the automatic removals only.
    std::vector<std::vector<int>> animalFaceSegments;
    std::vector<std::vector<std::pair<int, int>>> correspondences;
    bool automaticRemovals = false;
    UpAxis up;                           ///< the base's up axis: where the floor is (removesSupport)
};

/// The labels Eq. (1) is evaluated with: baseFaceLabels with the Finite Free parts that
/// any animal's correspondence pairs made Infinite Free (vdr/ReplacedSegments.h; the
/// energy does the same, so what was scored is what is merged).
std::vector<VdrLabel> effectiveBaseLabels(const MergeInputs& in);

/// Why a base segment was or was not removed automatically (Section 7.3).
struct RemovalDecision {
    int baseSegment = -1;
    int animal = -1, animalSegment = -1;  ///< the corresponding animal segment (condition 2)
    bool manyToOne = false;                ///< b is paired with several animal segments: no replacement
    /// b carries a restricted label (a seat's sitting space, a container's inside): it is
    /// the base's function, which no animal segment can replace.
    bool functional = false;
    bool revealsGash = false;              ///< condition 1 fails
    long long gashVoxels = 0;
    std::vector<int> adjacentNotOverlapped;  ///< condition 3 fails for these base segments
    /// Condition 1 read for the base: removing b would leave a cut in the rest of the base
    /// that no animal hides, larger than a quarter of b's area (checked when 1-3 hold).
    bool revealsBaseCut = false;
    double exposedCutArea = 0;
    /// b touches the floor (the design's lowest point, within max(voxel, 1 % of the base's
    /// height)) and no kept vertex of a does: removing b would take away a support.
    bool removesSupport = false;
    /// Removing b (after the removals decided before it) would cut the result into more
    /// pieces: the part of the animal b held would float (a horse's head above a rocking
    /// chair's removed back, its neck carved by the seat's sitting space). Section 7.3
    /// expects a contiguous result, so b stays.
    bool disconnects = false;
    bool removed = false;
};

struct MergeOptions {
    double voxelSize = 0;            ///< 0: bounding-box diagonal / 256
    int smoothingIterations = 4;
    double seamWidthVoxels = 3;
    double maxVoxels = 4e8;          ///< refuse larger dense estimates
    bool snapToInputs = true;        ///< step 6; false: the voxel surface everywhere
    /// Step 6: full snap this far (voxels) from every other shape -- where the seam's
    /// smoothing ends -- fading to nothing `snapFadeVoxels` closer.
    double snapVoxels = 3;
    double snapFadeVoxels = 1;
};

struct MergeStats {
    double voxelSize = 0;
    long long restrictedAnimalVoxels = 0;  ///< animal voxels removed by the VDR
    long long removedBaseVoxels = 0;
    long long seamVoxels = 0;
    std::vector<RemovalDecision> removals;  ///< automatic-removal decisions
    std::vector<int> removedBaseSegments;   ///< all removed base segments (user's and automatic)
    SnapStats snap;                         ///< step 6
    double seconds = 0;
};

struct MergeResult {
    TriangleMesh mesh;
    MergeStats stats;
};

using ProgressCallback = std::function<void(double fraction, const std::string& stage)>;

/// Throws UsageError for an impossible voxel size, Error("cancelled") when *cancel turns
/// true (checked between stages and during the zone pass).
MergeResult mergeVolumetric(const MergeInputs& inputs, const MergeOptions& options = {},
                            const ProgressCallback& progress = {}, const std::atomic<bool>* cancel = nullptr);

}  // namespace zm
