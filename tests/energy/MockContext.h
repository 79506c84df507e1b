#pragma once
// An EvaluationContext whose quantities the test sets by hand, so that each energy term
// can be checked against a value computed on paper.
#include <zoomorph/sdk/EvaluationContext.h>

#include <vector>

namespace zmtest {

class MockContext final : public zm::sdk::EvaluationContext {
public:
    std::vector<Eigen::Vector3d> restVertices, deformedVertices, normals, restHandles, handles, scales, gradient;
    std::vector<Eigen::Vector3i> faces;
    std::vector<Eigen::Vector3d> baseVertices;  ///< deformed base (coincidence)
    std::vector<Eigen::Vector3i> baseFaces;
    std::vector<std::int8_t> baseZones;  ///< per base face, +1 free / -1 restricted (empty: not provided)
    double adjacencyGap = 0;             ///< SDK 1.5: how far the base's parts come apart, over its diagonal
    std::vector<int> baseSegments;       ///< SDK 1.6: per base face, its segment id (empty: not provided)
    std::vector<int> offsets{0}, neighbours, samples;
    std::vector<std::uint8_t> salient, inside;
    std::vector<std::int8_t> zones;
    std::vector<double> distance;
    zm::sdk::SalientVisibility visibility, alone;  ///< alone: empty = not provided (the SDK default)
    bool valid = true;
    double geodesicDiameter = 1, normalizer = 1, diagonal = 1;
    Eigen::Vector3d upVector = Eigen::Vector3d::UnitY();

    /// Builds the CSR adjacency from an undirected edge list over n vertices.
    void setEdges(int n, const std::vector<std::pair<int, int>>& edges) {
        std::vector<std::vector<int>> lists(n);
        for (auto [a, b] : edges) {
            lists[a].push_back(b);
            lists[b].push_back(a);
        }
        offsets = {0};
        neighbours.clear();
        for (auto& l : lists) {
            neighbours.insert(neighbours.end(), l.begin(), l.end());
            offsets.push_back(static_cast<int>(neighbours.size()));
        }
    }

    template <typename T>
    static zm::sdk::ArrayView<T> v(const std::vector<T>& x) { return {x.data(), x.size()}; }

    zm::sdk::MeshView animalRest() override { return {v(restVertices), v(faces)}; }
    zm::sdk::MeshView animalDeformed() override { return {v(deformedVertices), v(faces)}; }
    zm::sdk::ArrayView<Eigen::Vector3d> animalVertexNormals() override { return v(normals); }
    zm::sdk::Adjacency animalVertexNeighbours() override { return {v(offsets), v(neighbours)}; }
    zm::sdk::ArrayView<std::uint8_t> animalFaceSalient() override { return v(salient); }
    zm::sdk::ArrayView<Eigen::Vector3d> animalRestHandles() override { return v(restHandles); }
    zm::sdk::ArrayView<Eigen::Vector3d> animalHandles() override { return v(handles); }
    bool animalDeformationValid() override { return valid; }
    double animalGeodesicDiameter() override { return geodesicDiameter; }
    double deformationNormalizer() override { return normalizer; }
    zm::sdk::MeshView baseRest() override { return {}; }
    zm::sdk::MeshView baseDeformed() override { return {v(baseVertices), v(baseFaces)}; }
    zm::sdk::ArrayView<std::int8_t> baseFaceZones() override { return v(baseZones); }
    double baseAdjacencyGap() override { return adjacencyGap; }
    zm::sdk::ArrayView<int> baseFaceSegments() override { return v(baseSegments); }
    zm::sdk::ArrayView<Eigen::Vector3d> baseSegmentScales() override { return v(scales); }
    zm::sdk::ArrayView<std::int8_t> animalVertexZones() override { return v(zones); }
    zm::sdk::ArrayView<std::uint8_t> animalVertexInsideBase() override { return v(inside); }
    zm::sdk::ArrayView<double> animalDistanceToBase() override { return v(distance); }
    zm::sdk::ArrayView<Eigen::Vector3d> animalDistanceGradient() override { return v(gradient); }
    zm::sdk::ArrayView<int> registrationSamples() override { return v(samples); }
    double sceneDiagonal() override { return diagonal; }
    Eigen::Vector3d up() override { return upVector; }
    const zm::sdk::SalientVisibility& salientVisibility() override { return visibility; }
    const zm::sdk::SalientVisibility& salientVisibilityAlone() override { return alone; }
};

}  // namespace zmtest
