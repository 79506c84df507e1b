#pragma once
// The eight views of the visual salience term (Eq. 6, Fig. 10): cameras evenly spaced on
// a horizontal ring (about the up axis) level with the shapes' centre, each at the
// smallest distance that shows both shapes whole. The base is drawn as an occluder only,
// the animal without its faces in restricted zones (they will be cut away), and each
// salient animal face with its own id; a salient face counts as visible in a view when
// at least one pixel of it survives the depth test.
#include "geometry/TriangleMesh.h"
#include "raster/Rasterizer.h"

#include <zoomorph/sdk/EvaluationContext.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace zm {

class SalienceViews {
public:
    SalienceViews(int resolution, int views, int upAxis);

    /// faceDrawn[f] = 0 hides animal face f (restricted); faceSalient[f] = 1 marks salient.
    void measure(const TriangleMesh& base, const TriangleMesh& animal, const std::vector<std::uint8_t>& faceDrawn,
                 const std::vector<std::uint8_t>& faceSalient, sdk::SalientVisibility& out);

private:
    /// The pixels of this view that the drawn salient faces can cover (with slack).
    std::optional<PixelRect> salientPixels(const Camera& camera, const TriangleMesh& animal) const;

    int views_;
    int upAxis_;
    Rasterizer rasterizer_;
    std::vector<std::int32_t> baseIds_, animalIds_;
    std::vector<std::uint8_t> seen_;
    std::vector<int> salientVertices_;  ///< vertices of the drawn salient faces (repeats allowed)
    TriangleMesh drawnAnimal_;
};

}  // namespace zm
