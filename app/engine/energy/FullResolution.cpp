#include "energy/FullResolution.h"

#include "energy/AnimalDeformerBinding.h"
#include "energy/AnimalPlacement.h"

namespace zm {

TriangleMesh deformedFullAnimal(const DesignProblem& problem, PluginHost& host, const Configuration& phi) {
    const auto deformer = bindAnimalDeformer(problem, host, true);
    TriangleMesh animal = problem.animal().mesh;
    const std::vector<Vec3> handles = unplacedHandles(phi, problem.animalCentre(), problem.up());
    deformer->deform({handles.data(), handles.size()}, animal.vertices);
    applyAnimalPlacement(animal.vertices, phi, problem.animalCentre(), problem.up());
    return animal;
}

Shape deformedFullBase(const DesignProblem& problem, const Configuration& phi) {
    Shape base = problem.base();
    problem.fullBaseModel().deform(phi.baseScales, base.mesh.vertices);
    return base;
}

}  // namespace zm
