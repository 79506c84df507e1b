#pragma once
// The animal deformation term E_df^a of Eq. (3) (paper Section 6.3):
//   E = D(φ_a) / D_m + C(φ_a)
// D: the ARAP energy (Sorkine & Alexa 2007, sdk/math/ArapEnergy.h) of the deformed animal
// proxy against its rest pose; D_m: context.deformationNormalizer() (the median energy of the
// correspondence search, 1 until known; a non-positive value is treated as 1); C = +∞ when
// !context.animalDeformationValid(), else 0.
//
// The ARAP precomputation (edges, cotangent weights) is cached per rest mesh, keyed by the
// rest mesh's data pointers, sizes, a fingerprint of a few vertices and faces, and the weight
// choice; it is rebuilt when any of them changes. evaluate() may be called from several
// threads at once (the cache is guarded, the scratch is per thread).
#include "zoomorph/sdk/EnergyTerm.h"
#include "zoomorph/sdk/math/ArapEnergy.h"

#include <cstdint>
#include <memory>
#include <mutex>

namespace zm::plugins::energy {

class AnimalDeformationTerm final : public sdk::EnergyTerm {
public:
    std::string id() const override { return "animal-deformation"; }
    std::string label() const override { return "Animal deformation (E_df^a)"; }
    sdk::ParameterSchema parameters() const override;
    bool deformationOnly() const override { return true; }
    double evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) override;
    /// SDK 1.1: E = D / D_m, so the search sets D_m from this term's raw values (Eq. 3).
    bool normalisedBySearchDm() const override { return true; }

    /// The cached precomputation for this rest mesh (built if needed).
    std::shared_ptr<const sdk::math::ArapEnergy> arapFor(sdk::MeshView rest, sdk::math::ArapEnergy::Weights weights);
    /// How many times the ARAP precomputation was built (tests check the caching).
    int rebuildCount() const;

private:
    struct Key {
        const void* vertices = nullptr;
        const void* faces = nullptr;
        std::size_t vertexCount = 0, faceCount = 0;
        std::uint64_t fingerprint = 0;
        int weights = -1;
        bool operator==(const Key&) const = default;
    };
    static Key keyOf(sdk::MeshView rest, sdk::math::ArapEnergy::Weights weights);

    mutable std::mutex mutex_;
    Key key_;
    std::shared_ptr<const sdk::math::ArapEnergy> arap_;
    int rebuilds_ = 0;
};

}  // namespace zm::plugins::energy
