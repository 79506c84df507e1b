#include "energy/EnergyEvaluator.h"

#include "core/Error.h"
#include "energy/AnimalDeformerBinding.h"
#include "energy/AnimalPlacement.h"
#include "energy/SalienceViews.h"
#include "vdr/ReplacedSegments.h"
#include "vdr/ZoneField.h"

#include <cmath>

namespace zm {

double EnergyBreakdown::term(const std::string& id) const {
    for (const TermValue& t : terms)
        if (t.id == id && !t.disabled) return t.value;
    return std::numeric_limits<double>::quiet_NaN();
}

/// The EvaluationContext of one evaluation: lazily computed, cached quantities.
class EnergyEvaluator::State final : public sdk::EvaluationContext {
public:
    State(const DesignProblem& p, GuardedDeformer& d, const double& dm)
        : problem_(p), deformer_(d), normalizer_(dm), zones_(p.baseProxy().mesh, p.baseProxyLabels()),
          views_(p.options().visibilityResolution, p.options().visibilityViews, p.base().annotations.up.axis) {
        animalRest_ = p.animalProxy().mesh.vertices;
        baseFaces_ = p.baseProxy().mesh.faces;
        animalFaces_ = p.animalProxy().mesh.faces;
        animalVertexSegments_ = vertexSegments(animalRest_.size(), animalFaces_, p.animalProxy().faceSegments);
        restHandles_ = deformer_.restHandles();
    }

    void begin(const Configuration& phi) {
        phi_ = &phi;
        if (phi.animalHandles.size() != restHandles_.size())
            throw UsageError("", "the configuration has " + std::to_string(phi.animalHandles.size()) +
                                     " animal handles, the " + problem_.deformerId() + " deformer has " +
                                     std::to_string(restHandles_.size()));
        haveAnimal_ = haveBase_ = haveZones_ = haveNormals_ = haveVisibility_ = haveValid_ = haveScales_ = haveGap_ = haveParts_ = false;
        if (!(phi.animalScale > 0) || !std::isfinite(phi.animalScale))
            throw UsageError("", "the configuration's animal scale must be a positive number");
        unscaled_ = unplacedHandles(phi, problem_.animalCentre(), problem_.up());
        if (phi.animalScale != restScale_ || phi.animalTurn != restTurn_) {
            // The rest the deformation energy compares against, scaled like the animal (ARAP
            // does not see the turn, so the mesh is only scaled; the rest handles are
            // positions in the base's frame and are placed fully).
            if (phi.animalScale != restScale_) {
                scaledRest_ = animalRest_;
                scaleAbout(scaledRest_, phi.animalScale, problem_.animalCentre());
            }
            scaledRestHandles_ = restHandles_;
            applyAnimalPlacement(scaledRestHandles_, phi, problem_.animalCentre(), problem_.up());
            restScale_ = phi.animalScale;
            restTurn_ = phi.animalTurn;
        }
    }

    // ---- animal
    sdk::MeshView animalRest() override { return view(restScale_ == 1.0 ? animalRest_ : scaledRest_, animalFaces_); }
    sdk::MeshView animalDeformed() override {
        ensureAnimal();
        return view(animalDeformed_, animalFaces_);
    }
    sdk::ArrayView<Eigen::Vector3d> animalVertexNormals() override {
        if (!haveNormals_) {
            ensureAnimal();
            vertexNormals(animalDeformed_, animalFaces_, normals_);
            haveNormals_ = true;
        }
        return {normals_.data(), normals_.size()};
    }
    sdk::Adjacency animalVertexNeighbours() override {
        const auto& a = problem_.animalAdjacency();
        return {{a.offsets.data(), a.offsets.size()}, {a.indices.data(), a.indices.size()}};
    }
    sdk::ArrayView<std::uint8_t> animalFaceSalient() override {
        return {problem_.animalFaceSalient().data(), problem_.animalFaceSalient().size()};
    }
    sdk::ArrayView<Eigen::Vector3d> animalRestHandles() override {
        const std::vector<Vec3>& h = restScale_ == 1.0 && restTurn_ == 0.0 ? restHandles_ : scaledRestHandles_;
        return {h.data(), h.size()};
    }
    sdk::ArrayView<Eigen::Vector3d> animalHandles() override {
        return {phi_->animalHandles.data(), phi_->animalHandles.size()};
    }
    bool animalDeformationValid() override {
        if (!haveValid_) {
            valid_ = deformer_.valid({unscaled_.data(), unscaled_.size()});  // C(φ_a) on the unscaled skeleton
            haveValid_ = true;
        }
        return valid_;
    }
    double animalGeodesicDiameter() override { return phi_->animalScale * problem_.animalGeodesicDiameter(); }
    double deformationNormalizer() override { return normalizer_; }

    // ---- base
    sdk::MeshView baseRest() override { return view(problem_.baseProxy().mesh.vertices, baseFaces_); }
    sdk::MeshView baseDeformed() override {
        ensureBase();
        return view(baseDeformed_, baseFaces_);
    }
    sdk::ArrayView<Eigen::Vector3d> baseSegmentScales() override {
        if (!haveScales_) {
            scales_ = problem_.baseModel().segmentScales(phi_->baseScales);
            haveScales_ = true;
        }
        return {scales_.data(), scales_.size()};
    }

    // ---- relations
    sdk::ArrayView<std::int8_t> animalVertexZones() override {
        ensureZones();
        return {result_.zone.data(), result_.zone.size()};
    }
    sdk::ArrayView<std::uint8_t> animalVertexInsideBase() override {
        ensureZones();
        return {result_.inside.data(), result_.inside.size()};
    }
    sdk::ArrayView<double> animalDistanceToBase() override {
        ensureZones();
        return {result_.distance.data(), result_.distance.size()};
    }
    sdk::ArrayView<Eigen::Vector3d> animalDistanceGradient() override {
        ensureZones();
        return {result_.gradient.data(), result_.gradient.size()};
    }
    sdk::ArrayView<int> registrationSamples() override {
        return {problem_.registrationSamples().data(), problem_.registrationSamples().size()};
    }
    double sceneDiagonal() override {
        ensureAnimal();
        ensureBase();
        Eigen::AlignedBox3d box;
        for (const Vec3& v : animalDeformed_) box.extend(v);
        for (const Vec3& v : baseDeformed_) box.extend(v);
        return box.diagonal().norm();
    }
    Eigen::Vector3d up() override {
        Eigen::Vector3d u = Eigen::Vector3d::Zero();
        u[problem_.base().annotations.up.axis] = problem_.base().annotations.up.sign;
        return u;
    }
    const sdk::SalientVisibility& salientVisibility() override {
        if (!haveVisibility_) {
            ensureZones();
            // A face in a restricted zone (two or more restricted corners) is not drawn.
            drawn_.resize(animalFaces_.size());
            for (std::size_t f = 0; f < animalFaces_.size(); ++f) {
                const Tri& t = animalFaces_[f];
                const int restricted = (result_.zone[t[0]] < 0) + (result_.zone[t[1]] < 0) + (result_.zone[t[2]] < 0);
                drawn_[f] = restricted < 2;
            }
            baseMesh_.faces = baseFaces_;
            baseMesh_.vertices = baseDeformed_;
            animalMesh_.faces = animalFaces_;
            animalMesh_.vertices = animalDeformed_;
            views_.measure(baseMesh_, animalMesh_, drawn_, problem_.animalFaceSalient(), visibility_);
            haveVisibility_ = true;
        }
        return visibility_;
    }
    const sdk::SalientVisibility& salientVisibilityAlone() override {
        if (!haveAlone_) {  // once per problem: the rest proxy, nothing hidden, no base
            TriangleMesh rest;
            rest.vertices = animalRest_;
            rest.faces = animalFaces_;
            views_.measure(TriangleMesh{}, rest, std::vector<std::uint8_t>(animalFaces_.size(), 1),
                           problem_.animalFaceSalient(), alone_);
            haveAlone_ = true;
        }
        return alone_;
    }

    double baseAdjacencyGap() override {
        if (!haveGap_) {  // on the proxy's model: the proxy keeps the segment borders (ShapeProxy)
            gap_ = problem_.baseAdjacencyGap(baseParts());
            haveGap_ = true;
        }
        return gap_;
    }
    sdk::ArrayView<std::int8_t> baseFaceZones() override {
        if (baseFaceZones_.empty()) {  // once per problem: the proxy's labels do not change
            const std::vector<VdrLabel>& labels = zones_.labels();
            baseFaceZones_.resize(labels.size());
            for (std::size_t f = 0; f < labels.size(); ++f) baseFaceZones_[f] = labels[f].alpha() < 0 ? -1 : 1;
        }
        return {baseFaceZones_.data(), baseFaceZones_.size()};
    }
    sdk::ArrayView<int> baseFaceSegments() override {
        const std::vector<int>& segments = problem_.baseProxy().faceSegments;  // the proxy keeps the segmentation
        if (segments.size() != baseFaces_.size()) return {};
        return {segments.data(), segments.size()};
    }

    const std::vector<Vec3>& deformedAnimal() { return animalDeformed_; }
    const std::vector<Vec3>& deformedBase() { return baseDeformed_; }
    const std::vector<std::int8_t>& zones() { return result_.zone; }
    void ensureAll() {
        ensureAnimal();
        ensureBase();
        ensureZones();
    }

private:
    template <typename V, typename F>
    static sdk::MeshView view(const V& vertices, const F& faces) {
        return {{vertices.data(), vertices.size()}, {faces.data(), faces.size()}};
    }
    void ensureAnimal() {
        if (haveAnimal_) return;
        deformer_.deform({unscaled_.data(), unscaled_.size()}, animalDeformed_);
        applyAnimalPlacement(animalDeformed_, *phi_, problem_.animalCentre(), problem_.up());
        haveAnimal_ = true;
    }
    /// The base parts' transforms (a sparse solve per axis): once per configuration, for
    /// the deformed base and the adjacency gap alike.
    const std::vector<PartTransform>& baseParts() {
        if (!haveParts_) {
            baseParts_ = problem_.baseModel().partTransforms(phi_->baseScales);
            haveParts_ = true;
        }
        return baseParts_;
    }
    void ensureBase() {
        if (haveBase_) return;
        problem_.baseModel().deform(baseParts(), baseDeformed_);
        haveBase_ = true;
    }
    void ensureZones() {
        if (haveZones_) return;
        ensureAnimal();
        ensureBase();
        zones_.updateVertices(baseDeformed_);
        zones_.evaluate(animalDeformed_, result_, /*reuseFaces=*/result_.size() == animalDeformed_.size());
        // The paired parts that the animal replaces lose their finite shells (ReplacedSegments.h).
        const std::vector<int>& baseSegments = problem_.baseProxy().faceSegments;
        const std::vector<int> replaced = replacedBaseSegments(
            {animalDeformed_, animalVertexSegments_, result_, baseDeformed_, baseFaces_, baseSegments, zones_.labels()},
            phi_->correspondence);
        if (!replaced.empty()) rezone(result_, labelsWithReplacedSegments(zones_.labels(), baseSegments, replaced));
        haveZones_ = true;
    }

    const DesignProblem& problem_;
    GuardedDeformer& deformer_;
    const double& normalizer_;
    ZoneField zones_;
    std::vector<int> animalVertexSegments_;  ///< segment of every animal proxy vertex
    SalienceViews views_;
    const Configuration* phi_ = nullptr;
    std::vector<Vec3> animalRest_, animalDeformed_, baseDeformed_, normals_, restHandles_, scales_;
    std::vector<Vec3> unscaled_, scaledRest_, scaledRestHandles_;  // see AnimalPlacement.h
    double restScale_ = 1, restTurn_ = 0;
    std::vector<Tri> baseFaces_, animalFaces_;
    ZoneQueryResult result_;
    std::vector<std::uint8_t> drawn_;
    std::vector<std::int8_t> baseFaceZones_;  ///< not reset by begin(), like alone_
    TriangleMesh baseMesh_, animalMesh_;
    sdk::SalientVisibility visibility_, alone_;
    bool haveAlone_ = false;  // not reset by begin(): it does not depend on the configuration
    bool valid_ = true;
    bool haveAnimal_ = false, haveBase_ = false, haveZones_ = false, haveNormals_ = false, haveVisibility_ = false,
         haveValid_ = false, haveScales_ = false, haveGap_ = false, haveParts_ = false;
    double gap_ = 0;
    std::vector<PartTransform> baseParts_;
};

EnergyEvaluator::EnergyEvaluator(const DesignProblem& problem, PluginHost& host, std::vector<std::string> termIds,
                                 const TermParameters& parameters)
    : problem_(problem) {
    if (termIds.empty()) termIds = host.defaultEnergyTermIds();
    if (termIds.empty())
        throw UsageError("", "no energy terms: no loaded plugin provides a default term (see `zoomorph plugins`)");
    checkTermParameters(host, termIds, parameters);
    deformer_ = bindAnimalDeformer(problem, host);
    for (const std::string& id : termIds) terms_.push_back(host.createEnergyTerm(id));
    termParameters_.resize(terms_.size());
    prepared_.assign(terms_.size(), false);
    for (const auto& [id, values] : parameters) {
        sdk::ParameterValues v;
        for (const auto& [name, value] : values) v.set(name, value);
        setTermParameters(id, v);
    }
    state_ = std::make_unique<State>(problem_, *deformer_, deformationNormalizer_);
}

EnergyEvaluator::~EnergyEvaluator() = default;

Configuration EnergyEvaluator::restConfiguration() const {
    Configuration c;
    c.animalHandles = deformer_->restHandles();
    c.baseScales = problem_.baseModel().restParameters();
    c.baseName = problem_.base().name;
    c.animalName = problem_.animal().name;
    c.deformer = problem_.deformerId();
    return c;
}

int EnergyEvaluator::handleCount() const { return static_cast<int>(deformer_->restHandles().size()); }

void EnergyEvaluator::setTermParameters(const std::string& termId, const sdk::ParameterValues& values) {
    for (std::size_t i = 0; i < terms_.size(); ++i)
        if (terms_[i]->id() == termId) {
            termParameters_[i] = values;
            prepared_[i] = false;
            return;
        }
    throw UsageError("", "no energy term '" + termId + "' in this evaluation");
}

std::vector<std::string> EnergyEvaluator::termIds() const {
    std::vector<std::string> ids;
    for (const auto& t : terms_) ids.push_back(t->id());
    return ids;
}

bool EnergyEvaluator::baseFeasible(const Configuration& phi) {
    EnergyWeights only;  // weight 0: a term is not evaluated at all (run)
    for (const auto& t : terms_) only[t->id()] = t->isBaseRegulariser() ? 1.0 : 0.0;
    return run(phi, only, true).valid();
}

std::vector<std::string> EnergyEvaluator::baseRegulariserIds() const {
    std::vector<std::string> ids;
    for (const auto& t : terms_)
        if (t->isBaseRegulariser()) ids.push_back(t->id());
    return ids;
}

EnergyBreakdown EnergyEvaluator::evaluate(const Configuration& phi, const EnergyWeights& weights) {
    return run(phi, weights, false);
}

EnergyBreakdown EnergyEvaluator::evaluateDeformationOnly(const Configuration& phi, const EnergyWeights& weights) {
    return run(phi, weights, true);
}

EnergyBreakdown EnergyEvaluator::run(const Configuration& phi, const EnergyWeights& weights, bool deformationOnly) {
    if (phi.baseScales.size() != static_cast<std::size_t>(problem_.baseModel().parameterCount()))
        throw UsageError("", "the configuration has " + std::to_string(phi.baseScales.size()) +
                                 " base scales, the base model has " +
                                 std::to_string(problem_.baseModel().parameterCount()));
    state_->begin(phi);
    EnergyBreakdown out;
    for (std::size_t i = 0; i < terms_.size(); ++i) {
        GuardedEnergyTerm& term = *terms_[i];
        if (deformationOnly && !term.deformationOnly()) continue;
        TermValue tv;
        tv.id = term.id();
        tv.label = term.label();
        tv.normalisedBySearchDm = term.normalisedBySearchDm();
        auto w = weights.find(tv.id);
        tv.weight = w == weights.end() ? 1.0 : w->second;
        if (tv.weight == 0) {  // weight 0: the term does not matter; skip its cost
            out.terms.push_back(tv);
            continue;
        }
        if (!prepared_[i]) prepared_[i] = term.prepare(*state_, termParameters_[i]);  // once per problem (SDK 1.1)
        const std::optional<double> value = term.evaluate(*state_, termParameters_[i]);
        if (!value) {
            tv.disabled = true;
            tv.message = "disabled";
        } else {
            tv.value = *value;
            out.total += tv.weight * tv.value;
        }
        out.terms.push_back(tv);
    }
    if (std::isnan(out.total)) out.total = std::numeric_limits<double>::infinity();
    return out;
}

const std::vector<Vec3>& EnergyEvaluator::deformedAnimal() const { return state_->deformedAnimal(); }
const std::vector<Vec3>& EnergyEvaluator::deformedBase() const { return state_->deformedBase(); }
const std::vector<std::int8_t>& EnergyEvaluator::animalZones() const { return state_->zones(); }
GuardedDeformer& EnergyEvaluator::deformer() { return *deformer_; }

}  // namespace zm
