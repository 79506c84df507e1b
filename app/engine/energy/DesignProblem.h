#pragma once
// Everything about a (base, animal) pair that does not change during optimisation,
// computed once: the animal placed into the base's frame, decimated proxies of both with
// their segmentations/labels/weights carried over, the base deformation model, the
// animal's adjacency, salience, registration samples and geodesic diameter K_g.
//
// Placement: the animal is scaled uniformly so that its bounding-box diagonal equals the
// base's, and centred on the base's bounding-box centre. This is the "rest" the animal
// deformation energy compares against, so fitting the animal to the base's size is free
// and only changes of shape cost energy.
//
// Immutable after construction and shared by the per-thread EnergyEvaluators.
#include "deform/BaseDeformation.h"
#include "geometry/MeshAdjacency.h"
#include "shape/Shape.h"
#include "vdr/ZoneFunction.h"

#include <zoomorph/sdk/AnimalDeformer.h>

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace zm {

struct ProblemOptions {
    int baseProxyFaces = 4000;    ///< faces of the base proxy (0: no decimation)
    int animalProxyFaces = 4000;  ///< faces of the animal proxy (0: no decimation)
    int registrationSamples = 1500;
    int visibilityResolution = 96;  ///< pixels per side of each salience view
    int visibilityViews = 8;        ///< cameras on the horizontal ring (Eq. 6)
    /// Deformer parameter overrides (e.g. {"warm-start", 0} for history-independent,
    /// reproducible evaluations); the rest keep the deformer's declared defaults.
    std::map<std::string, double> deformerParameters;
};

class DesignProblem {
public:
    /// Throws InputError naming the shape when it cannot be used: base unsegmented,
    /// animal without a deformer, weights that do not fit, ...
    DesignProblem(const Shape& base, const Shape& animal, const ProblemOptions& options = {});
    ~DesignProblem();

    const ProblemOptions& options() const { return options_; }
    const Shape& base() const { return base_; }              ///< full resolution
    const Shape& animal() const { return animal_; }          ///< full resolution, placed
    const Shape& baseProxy() const { return *baseProxy_; }
    const Shape& animalProxy() const { return *animalProxy_; }
    const BaseDeformationModel& baseModel() const { return *baseModel_; }
    const BaseDeformationModel& fullBaseModel() const { return *fullBaseModel_; }
    /// BaseDeformationModel::adjacencyGap of the proxy's parts under these transforms, over
    /// the base's diagonal (EvaluationContext::baseAdjacencyGap, SDK 1.5).
    double baseAdjacencyGap(const std::vector<PartTransform>& parts) const {
        return baseModel_->adjacencyGap(parts) / base_.mesh.bounds().diagonal().norm();
    }
    const std::vector<VdrLabel>& baseProxyLabels() const { return baseLabels_; }

    /// The animal deformer id ("lbs", "ffd" or a plugin's, ShapeAnnotations::deformerId()) and
    /// the rig of the proxy / of the full mesh (views into this problem).
    const std::string& deformerId() const { return deformerId_; }
    sdk::AnimalRig proxyRig() const;
    sdk::AnimalRig fullRig() const;

    const VertexAdjacency& animalAdjacency() const { return animalAdjacency_; }
    const std::vector<std::uint8_t>& animalFaceSalient() const { return salient_; }
    const std::vector<int>& registrationSamples() const { return samples_; }
    double animalGeodesicDiameter() const { return geodesicDiameter_; }
    /// The similarity that placed the animal: p_placed = scale · p + offset.
    double placementScale() const { return placementScale_; }
    const Vec3& placementOffset() const { return placementOffset_; }
    /// The centre about which Configuration::animalScale scales the animal (its placed
    /// bounding-box centre, which is the base's bounding-box centre).
    const Vec3& animalCentre() const { return animalCentre_; }
    /// The base's up direction (unit vector along its annotated up axis): the axis of
    /// Configuration::animalTurn.
    Vec3 up() const;

private:
    sdk::AnimalRig rigFor(const Shape& shape, const Eigen::MatrixXd* weights) const;

    ProblemOptions options_;
    Shape base_, animal_;
    std::unique_ptr<Shape> baseProxy_, animalProxy_;
    std::unique_ptr<BaseDeformationModel> baseModel_, fullBaseModel_;
    std::vector<VdrLabel> baseLabels_;
    std::string deformerId_;
    std::vector<std::array<int, 2>> bones_;
    Eigen::MatrixXd proxyWeights_;
    VertexAdjacency animalAdjacency_;
    std::vector<std::uint8_t> salient_;
    std::vector<int> samples_;
    double geodesicDiameter_ = 1;
    double placementScale_ = 1;
    Vec3 placementOffset_ = Vec3::Zero();
    Vec3 animalCentre_ = Vec3::Zero();
};

}  // namespace zm
