#include "shape/Annotations.h"

#include "core/Error.h"

namespace zm {

UpAxis UpAxis::parse(const std::string& text) {
    std::string t = text;
    int sign = 1;
    if (!t.empty() && (t[0] == '+' || t[0] == '-')) {
        sign = t[0] == '-' ? -1 : 1;
        t = t.substr(1);
    }
    if (t.size() == 1 && t[0] >= 'x' && t[0] <= 'z') return UpAxis{t[0] - 'x', sign};
    if (t.size() == 1 && t[0] >= 'X' && t[0] <= 'Z') return UpAxis{t[0] - 'X', sign};
    throw InputError("", "invalid up axis '" + text + "' (expected one of +x -x +y -y +z -z)");
}

std::string UpAxis::toString() const {
    return std::string(sign < 0 ? "-" : "+") + static_cast<char>('x' + axis);
}

Vec3 UpAxis::vector() const {
    Vec3 v = Vec3::Zero();
    v[axis] = sign;
    return v;
}

std::string ShapeAnnotations::deformerId() const {
    if (lbs) return "lbs";
    if (ffd) return "ffd";
    if (pluginDeformer) return pluginDeformer->type;
    return {};
}

void ShapeAnnotations::clearDeformer() {
    lbs.reset();
    ffd.reset();
    pluginDeformer.reset();
}

std::string toString(ShapeRole role) { return role == ShapeRole::Base ? "base" : "animal"; }

ShapeRole parseRole(const std::string& text) {
    if (text == "base") return ShapeRole::Base;
    if (text == "animal") return ShapeRole::Animal;
    throw InputError("", "invalid role '" + text + "' (expected \"base\" or \"animal\")");
}

}  // namespace zm
