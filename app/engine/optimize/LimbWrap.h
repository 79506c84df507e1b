#pragma once
// Wrapping a limb around a stout base part: the bending half of the local transforms of
// Section 7.1 ("local transformations that align each animal segment a_i to b_i"; the paper
// uses non-rigid ICP, which bends a tentacle onto a mug's body rather than scaling it over it).
//
// SegmentAlignment lays an elongated limb along an elongated base part (a tentacle down a chair
// leg). A part that is neither long nor flat — a mug's or a vase's body, about as tall as it is
// wide — has no axis to lay a limb along; there the limb is bent around the part's up axis:
// its root on the part's surface where the limb leaves the body, its length running round the
// part (rising or falling as the limb did), its inner side on the part's outer surface. Lengths
// along the limb and its cross-section are kept (the map is an isometry of the limb's centre
// line up to the bend), so the ARAP fit that follows (CorrespondenceSearch::fitPose) poses the
// limb's chain of bones round the part instead of stretching them over it.
#include "geometry/TriangleMesh.h"

#include <optional>
#include <vector>

namespace zm {

struct LimbWrapOptions {
    /// A limb: its largest principal standard deviation at least `elongation` times the second,
    /// its junction at least `limbOffset` of that deviation from its centroid (as
    /// AlignmentOptions).
    double elongation = 2.0;
    double limbOffset = 0.5;
    /// A stout part: its largest principal standard deviation at most this factor times its
    /// smallest (a plate — a seat, a table top, a chair's back — or a post is not wrapped).
    double stoutness = 2.5;
    /// The longest turn round the part; a longer limb rises or falls more steeply instead.
    double maxTurn = 1.75 * 3.14159265358979323846;
    int angleBins = 24, heightBins = 8;  ///< resolution of the part's outer radius R(θ, h)
    int lengthBins = 12;                 ///< resolution of the limb's inner side along its length
};

class LimbWrap;

/// Where the animal's body stays while its limb wraps a part, and which way the limb turns.
struct WrapSide {
    /// Horizontal direction from the part's axis towards the animal's body: the limb's root
    /// goes onto the part's surface on that side (the body beside the part, not inside it).
    /// Zero: where the limb points away from its body, else where its root already is.
    Vec3 bodyDirection = Vec3::Zero();
    /// The base's mirror-plane normal times the side the limb is on, or zero: the limb then
    /// turns towards its own side (a mirrored pair of tentacles hugs a mug's body from the
    /// animal's side round both sides).
    Vec3 mirrorNormal = Vec3::Zero();
};

/// The wrap of `limb` (points in the base's frame, attached to its body at `junction`) round
/// `part` (all of the base segment's points; the up axis `up` is a unit axis), or nullopt when
/// the limb is not a limb or the part is not stout.
std::optional<LimbWrap> wrapLimb(const std::vector<Vec3>& limb, const Vec3& junction, const std::vector<Vec3>& part,
                                 const Vec3& up, const WrapSide& side = {}, const LimbWrapOptions& options = {});

/// The bend of one limb round one part (see the header comment); apply() maps a limb point.
class LimbWrap {
public:
    Vec3 apply(const Vec3& p) const;

    /// Where the limb's root (its junction) lands.
    Vec3 rootTarget() const { return apply(root_); }
    double turnAngle() const { return turnPerLength_ * length_; }  ///< radians round the axis, signed

private:
    friend std::optional<LimbWrap> wrapLimb(const std::vector<Vec3>&, const Vec3&, const std::vector<Vec3>&, const Vec3&,
                                            const WrapSide&, const LimbWrapOptions&);
    double partRadius(double theta, double height) const;
    double innerSide(double t) const;

    // The part: axis through axisPoint along up_; R(θ, h) in bins.
    Vec3 axisPoint_ = Vec3::Zero(), up_ = Vec3::UnitY(), zeroDir_ = Vec3::UnitX(), quarterDir_ = Vec3::UnitZ();
    double heightMin_ = 0, heightMax_ = 0;
    int angleBins_ = 1, heightBins_ = 1;
    std::vector<double> radius_;
    // The limb: root, unit frame (along root → tip, inward: the side that goes onto the part).
    Vec3 root_ = Vec3::Zero(), along_ = Vec3::UnitX(), inward_ = Vec3::UnitY(), binormal_ = Vec3::UnitZ();
    double length_ = 0;
    std::vector<double> inner_;  ///< per length bin, the limb's extent along `inward` (its inner side)
    // The path: angle, height and slope.
    double theta0_ = 0, height0_ = 0, turnPerLength_ = 0, risePerLength_ = 0;
};

}  // namespace zm
