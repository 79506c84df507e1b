#include "proxy/ShapeProxy.h"

#include "proxy/AttributeTransfer.h"
#include "proxy/MeshDecimation.h"

#include <map>
#include <tuple>

namespace zm {

std::vector<int> labelBorderClasses(const Shape& full) {
    if (full.annotations.role != ShapeRole::Base) return {};
    std::map<std::tuple<int, int, double>, int> ids;
    std::vector<int> classes(full.mesh.faceCount());
    for (int f = 0; f < full.mesh.faceCount(); ++f) {
        const VdrLabel label = full.faceLabel(f);
        const int segment = full.segmented() ? full.faceSegments[f] : -1;
        classes[f] = ids.try_emplace({segment, label.alpha(), label.distance}, static_cast<int>(ids.size())).first->second;
    }
    return classes;
}

std::unique_ptr<Shape> makeProxyShape(const Shape& full, int targetFaces, Eigen::MatrixXd* weightsOut) {
    auto proxy = std::make_unique<Shape>();
    proxy->name = full.name + " (proxy)";
    proxy->annotations = full.annotations;
    proxy->annotations.faceOverrides.clear();  // face indices differ; overrides are carried below
    if (targetFaces <= 0 || full.mesh.faceCount() <= targetFaces) {
        proxy->mesh = full.mesh;
        proxy->faceSegments = full.faceSegments;
        proxy->annotations.faceOverrides = full.annotations.faceOverrides;
        if (weightsOut && full.annotations.lbs) *weightsOut = full.annotations.lbs->weights;
        return proxy;
    }
    proxy->mesh = decimateMesh(full.mesh, targetFaces, labelBorderClasses(full));
    const std::vector<int> closest = closestSourceFaces(full.mesh, proxy->mesh);
    if (full.segmented()) {
        proxy->faceSegments.reserve(closest.size());
        for (int f : closest) proxy->faceSegments.push_back(full.faceSegments[f]);
    }
    for (int f = 0; f < static_cast<int>(closest.size()); ++f)
        if (auto it = full.annotations.faceOverrides.find(closest[f]); it != full.annotations.faceOverrides.end())
            proxy->annotations.faceOverrides[f] = it->second;
    if (weightsOut && full.annotations.lbs && full.annotations.lbs->weights.size())
        *weightsOut = transferVertexRows(full.mesh, full.annotations.lbs->weights, proxy->mesh, true);
    if (proxy->annotations.lbs) proxy->annotations.lbs->weights.resize(0, 0);  // held in proxyWeights_
    return proxy;
}

}  // namespace zm
