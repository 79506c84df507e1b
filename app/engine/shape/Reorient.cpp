#include "shape/Reorient.h"

#include "core/Error.h"

#include <cmath>
#include <numbers>

namespace zm {

Eigen::Matrix3d rotationBetweenAxes(const UpAxis& from, const UpAxis& to) {
    const Vec3 a = from.vector(), b = to.vector();
    if (a == b) return Eigen::Matrix3d::Identity();
    if (a == -b) {
        // Half-turn about any axis perpendicular to both.
        Vec3 axis = Vec3::Zero();
        axis[(from.axis + 1) % 3] = 1;
        return Eigen::AngleAxisd(std::numbers::pi, axis).toRotationMatrix();
    }
    return Eigen::Quaterniond::FromTwoVectors(a, b).toRotationMatrix();
}

void rotateShape(Shape& shape, const Eigen::Matrix3d& rotation) {
    const Vec3 centre = shape.mesh.bounds().center();
    const Vec3 t = centre - rotation * centre;
    shape.mesh.transform(rotation, t);
    if (shape.annotations.lbs)
        for (Vec3& j : shape.annotations.lbs->skeleton.joints) j = rotation * j + t;
}

void makeUpright(Shape& shape, const UpAxis& currentUp) {
    rotateShape(shape, rotationBetweenAxes(currentUp, UpAxis{1, 1}));
    shape.annotations.up = UpAxis{1, 1};
}

std::string rotationCaveat(const Shape& shape) {
    if (!shape.annotations.pluginDeformer) return {};
    return "the \"" + shape.annotations.pluginDeformer->type +
           "\" deformer block is written back as it was: axes or positions in it are not rotated with the mesh; check it";
}

Eigen::Matrix3d parseRotation(const std::string& text) {
    if (auto gt = text.find('>'); gt != std::string::npos)
        return rotationBetweenAxes(UpAxis::parse(text.substr(0, gt)), UpAxis::parse(text.substr(gt + 1)));
    auto colon = text.find(':');
    if (colon == 1 && text[0] >= 'x' && text[0] <= 'z') {
        try {
            std::size_t used = 0;
            const std::string deg = text.substr(2);
            double d = std::stod(deg, &used);
            if (used == deg.size() && std::isfinite(d)) {
                Vec3 axis = Vec3::Zero();
                axis[text[0] - 'x'] = 1;
                return Eigen::AngleAxisd(d * std::numbers::pi / 180.0, axis).toRotationMatrix();
            }
        } catch (const std::exception&) {
        }
    }
    throw UsageError("", "invalid rotation '" + text + "' (expected AXIS:DEGREES like x:90, or FROM>TO like +z>+y)");
}

}  // namespace zm
