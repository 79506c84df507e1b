#pragma once
// The annotations of a shape (NAME.shape.json, format documented in docs/formats.md).
// Plain data; reading/writing lives in shape/AnnotationsJson.cpp.
#include "shape/Skeleton.h"

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace zm {

enum class ShapeRole { Base, Animal };

/// Up axis of a shape as stored ("+y", "-z", ...): axis 0..2 and sign ±1.
struct UpAxis {
    int axis = 1;
    int sign = 1;
    static UpAxis parse(const std::string& text);  ///< throws InputError on bad text
    std::string toString() const;
    Vec3 vector() const;
    bool operator==(const UpAxis&) const = default;
};

/// The label (α, β) of Section 6.1: zone type α (free = 1, restricted = -1) and the
/// distance threshold β (may be +∞). See Eq. (1).
struct VdrLabel {
    enum class Zone { Free = 1, Restricted = -1 };
    Zone zone = Zone::Free;
    double distance = std::numeric_limits<double>::infinity();

    int alpha() const { return static_cast<int>(zone); }
    bool infinite() const { return distance == std::numeric_limits<double>::infinity(); }
    bool operator==(const VdrLabel&) const = default;
};

struct SegmentInfo {
    std::string name;
    VdrLabel vdr;          ///< only meaningful for base shapes
    bool salient = false;  ///< visual salience (Section 6.3), mainly for animals
    bool operator==(const SegmentInfo&) const = default;
};

/// Per-face override of the segment's VDR label and/or salience.
struct FaceOverride {
    std::optional<VdrLabel> vdr;
    std::optional<bool> salient;
    bool operator==(const FaceOverride&) const = default;
};

/// Linear blend skinning deformer: skeleton + weights, inline or in .tgf/.dmat files.
struct LbsDeformerSpec {
    std::string skeletonFile;  ///< relative to the JSON file; empty when inline
    std::string weightsFile;   ///< relative to the JSON file; empty when inline
    Skeleton skeleton;
    SkinningWeights weights;   ///< vertices × bones (may be empty until loaded)
};

/// Free-form deformation with a lattice of nx × ny × nz control points.
struct FfdDeformerSpec {
    int nx = 4, ny = 4, nz = 4;
    bool operator==(const FfdDeformerSpec&) const = default;
};

/// A deformer the engine does not know (SDK 1.3): the `.shape.json` "deformer" object of
/// any type other than "lbs"/"ffd", kept as its JSON text (compact, keys in file order) and
/// handed to the plugin whose deformer id is `type` (AnimalRig::deformerBlock). Written back
/// unchanged on save.
struct PluginDeformerSpec {
    std::string type;
    std::string json;  ///< the whole object, "type" included
    bool operator==(const PluginDeformerSpec&) const = default;
};

/// Deformation constraints of base shapes (Section 6.2).
struct EqualScaleConstraint {
    std::vector<int> segments;
    std::vector<int> axes;  ///< subset of {0,1,2}
    bool operator==(const EqualScaleConstraint&) const = default;
};

struct BaseConstraints {
    std::vector<std::vector<int>> sharedTransformGroups;  ///< segments sharing one transform
    std::vector<EqualScaleConstraint> equalScales;
    bool empty() const { return sharedTransformGroups.empty() && equalScales.empty(); }
    bool operator==(const BaseConstraints&) const = default;
};

struct ShapeAnnotations {
    static constexpr int kFormatVersion = 1;

    int formatVersion = kFormatVersion;
    std::string name;
    std::string category;
    std::vector<std::string> tags;
    ShapeRole role = ShapeRole::Base;
    UpAxis up;
    std::map<int, SegmentInfo> segments;
    std::map<int, FaceOverride> faceOverrides;  ///< keyed by face index
    std::optional<LbsDeformerSpec> lbs;
    std::optional<FfdDeformerSpec> ffd;
    std::optional<PluginDeformerSpec> pluginDeformer;  ///< at most one of lbs, ffd, pluginDeformer
    BaseConstraints constraints;

    /// The deformer id the annotations choose: "lbs", "ffd", the plugin block's type, or
    /// empty when the shape has no deformer.
    std::string deformerId() const;
    bool hasDeformer() const { return !deformerId().empty(); }
    void clearDeformer();
};

std::string toString(ShapeRole role);
ShapeRole parseRole(const std::string& text);  ///< throws InputError

}  // namespace zm
