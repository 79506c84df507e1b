#include "energy/DesignProblem.h"

#include "core/Error.h"
#include "proxy/ShapeProxy.h"

#include <algorithm>

namespace zm {

DesignProblem::DesignProblem(const Shape& base, const Shape& animal, const ProblemOptions& options)
    : options_(options), base_(base), animal_(animal) {
    if (!base_.segmented()) throw InputError(base_.name, "the base shape needs a segmentation (NAME.seg or --seg)");
    if (base_.annotations.role != ShapeRole::Base)
        throw InputError(base_.name, "is annotated as an animal shape, not a base shape");
    if (animal_.annotations.role != ShapeRole::Animal)
        throw InputError(animal_.name, "is annotated as a base shape, not an animal shape");
    if (animal_.annotations.lbs) {
        deformerId_ = "lbs";
        const auto& lbs = *animal_.annotations.lbs;
        if (lbs.skeleton.empty()) throw InputError(animal_.name, "the LBS deformer has no skeleton");
        if (lbs.weights.rows() != animal_.mesh.vertexCount() || lbs.weights.cols() != lbs.skeleton.boneCount())
            throw InputError(animal_.name, "the LBS deformer needs skinning weights with one row per vertex and one column per bone");
    } else if (animal_.annotations.hasDeformer()) {
        deformerId_ = animal_.annotations.deformerId();  // ffd, or a plugin's (SDK 1.3)
    } else {
        throw InputError(animal_.name, "the animal has no deformer (annotations \"deformer\": lbs with a skeleton, "
                                       "ffd, or a plugin deformer's type)");
    }

    // Place the animal in the base's frame (see the header).
    const auto baseBox = base_.mesh.bounds(), animalBox = animal_.mesh.bounds();
    const double animalDiagonal = animalBox.diagonal().norm();
    if (!(animalDiagonal > 0)) throw InputError(animal_.name, "the animal mesh has zero size");
    placementScale_ = baseBox.diagonal().norm() / animalDiagonal;
    placementOffset_ = baseBox.center() - placementScale_ * animalBox.center();
    animalCentre_ = baseBox.center();
    for (Vec3& v : animal_.mesh.vertices) v = placementScale_ * v + placementOffset_;
    if (animal_.annotations.lbs)
        for (Vec3& j : animal_.annotations.lbs->skeleton.joints) j = placementScale_ * j + placementOffset_;

    baseProxy_ = makeProxyShape(base_, options_.baseProxyFaces, nullptr);
    animalProxy_ = makeProxyShape(animal_, options_.animalProxyFaces, &proxyWeights_);
    fullBaseModel_ = std::make_unique<BaseDeformationModel>(base_);
    BaseModelOptions proxyModel;  // the full model's grounded ties, not the proxy's own
    proxyModel.groundedPartsShareHeight = false;
    proxyModel.extraEqualScales = fullBaseModel_->derivedEqualScales();
    baseModel_ = std::make_unique<BaseDeformationModel>(*baseProxy_, proxyModel);
    baseLabels_ = faceLabels(*baseProxy_);
    if (baseModel_->parameterCount() != fullBaseModel_->parameterCount())
        throw InputError(base_.name, "the proxy lost a segment (a segment is too small for the proxy size; raise the proxy face count)");

    if (animal_.annotations.lbs)
        for (const Bone& b : animal_.annotations.lbs->skeleton.bones) bones_.push_back({b.parent, b.child});

    const Shape& a = *animalProxy_;
    animalAdjacency_ = vertexAdjacency(a.mesh);
    salient_.resize(a.mesh.faceCount());
    for (int f = 0; f < a.mesh.faceCount(); ++f) salient_[f] = a.faceSalient(f) ? 1 : 0;
    // Registration samples V_r: an even stride over the vertices (deterministic).
    const int n = a.mesh.vertexCount();
    const int want = std::min(n, std::max(1, options_.registrationSamples));
    for (int k = 0; k < want; ++k) samples_.push_back(static_cast<int>(static_cast<long long>(k) * n / want));
    geodesicDiameter_ = geodesicDiameter(a.mesh, animalAdjacency_);
}

DesignProblem::~DesignProblem() = default;

sdk::AnimalRig DesignProblem::rigFor(const Shape& shape, const Eigen::MatrixXd* weights) const {
    sdk::AnimalRig rig;
    rig.restMesh.vertices = {shape.mesh.vertices.data(), shape.mesh.vertices.size()};
    rig.restMesh.faces = {shape.mesh.faces.data(), shape.mesh.faces.size()};
    rig.faceSegments = {shape.faceSegments.data(), shape.faceSegments.size()};
    if (animal_.annotations.lbs) {
        const auto& joints = animal_.annotations.lbs->skeleton.joints;
        rig.joints = {joints.data(), joints.size()};
        rig.bones = {bones_.data(), bones_.size()};
        rig.weights = weights;
    }
    if (animal_.annotations.ffd)
        rig.lattice = {animal_.annotations.ffd->nx, animal_.annotations.ffd->ny, animal_.annotations.ffd->nz};
    if (animal_.annotations.pluginDeformer) rig.deformerBlock = animal_.annotations.pluginDeformer->json;
    rig.placementScale = placementScale_;
    rig.placementOffset = {placementOffset_.x(), placementOffset_.y(), placementOffset_.z()};
    return rig;
}

Vec3 DesignProblem::up() const {
    Vec3 u = Vec3::Zero();
    u[base_.annotations.up.axis] = base_.annotations.up.sign;
    return u;
}

sdk::AnimalRig DesignProblem::proxyRig() const { return rigFor(*animalProxy_, &proxyWeights_); }

sdk::AnimalRig DesignProblem::fullRig() const {
    return rigFor(animal_, animal_.annotations.lbs ? &animal_.annotations.lbs->weights : nullptr);
}

}  // namespace zm
