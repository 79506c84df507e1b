#include "optimize/LimbWrap.h"

#include "optimize/PrincipalAxes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace zm {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

/// A unit vector perpendicular to `up`.
Vec3 perpendicularTo(const Vec3& up) {
    const Vec3 trial = std::abs(up.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    return (trial - trial.dot(up) * up).normalized();
}

/// `v` without its component along the unit `axis`.
Vec3 without(const Vec3& v, const Vec3& axis) { return v - v.dot(axis) * axis; }

/// Fills the empty (negative) entries of a row by the nearest filled entry, circularly when
/// `circular`; an all-empty row stays empty.
void fillRow(std::vector<double>& row, bool circular) {
    const int n = static_cast<int>(row.size());
    std::vector<double> filled = row;
    for (int i = 0; i < n; ++i) {
        if (row[i] >= 0) continue;
        for (int d = 1; d < n; ++d) {
            const int lo = circular ? (i - d + n) % n : i - d, hi = circular ? (i + d) % n : i + d;
            if (lo >= 0 && row[lo] >= 0) { filled[i] = row[lo]; break; }
            if (hi < n && row[hi] >= 0) { filled[i] = row[hi]; break; }
        }
    }
    row = filled;
}

}  // namespace

double LimbWrap::partRadius(double theta, double height) const {
    // Bilinear in (θ, h) between bin centres; θ wraps round.
    const double a = (theta / kTwoPi - std::floor(theta / kTwoPi)) * angleBins_ - 0.5;
    const double span = std::max(heightMax_ - heightMin_, 1e-12);
    const double hb = std::clamp((height - heightMin_) / span * heightBins_ - 0.5, 0.0, heightBins_ - 1.0);
    const int a0 = static_cast<int>(std::floor(a)), h0 = static_cast<int>(std::floor(hb));
    const double fa = a - a0, fh = hb - h0;
    auto at = [&](int ai, int hi) {
        ai = ((ai % angleBins_) + angleBins_) % angleBins_;
        hi = std::clamp(hi, 0, heightBins_ - 1);
        return radius_[static_cast<std::size_t>(hi) * angleBins_ + ai];
    };
    return (1 - fh) * ((1 - fa) * at(a0, h0) + fa * at(a0 + 1, h0)) + fh * ((1 - fa) * at(a0, h0 + 1) + fa * at(a0 + 1, h0 + 1));
}

double LimbWrap::innerSide(double t) const {
    const int n = static_cast<int>(inner_.size());
    const double x = std::clamp(t / std::max(length_, 1e-12) * n - 0.5, 0.0, n - 1.0);
    const int i = std::min(static_cast<int>(x), n - 1);
    const double f = x - i;
    return i + 1 < n ? (1 - f) * inner_[i] + f * inner_[i + 1] : inner_[i];
}

Vec3 LimbWrap::apply(const Vec3& p) const {
    const Vec3 d = p - root_;
    const double t = d.dot(along_), u = d.dot(inward_), w = d.dot(binormal_);
    const double theta = theta0_ + turnPerLength_ * t;
    const double rawHeight = height0_ + risePerLength_ * t;
    const double height = std::clamp(rawHeight, heightMin_, heightMax_);
    const Vec3 n = std::cos(theta) * zeroDir_ + std::sin(theta) * quarterDir_;  // outward
    const Vec3 round = up_.cross(n);                                            // along θ
    // The path's tangent: round the axis, rising as the limb did until the part ends.
    const double rise = rawHeight == height ? risePerLength_ : 0.0;
    Vec3 tangent = turnPerLength_ * (partRadius(theta, height) + innerSide(t)) * round + rise * up_;
    tangent = tangent.norm() > 1e-12 ? Vec3(tangent.normalized()) : Vec3(turnPerLength_ >= 0 ? round : Vec3(-round));  // on the axis itself
    // along → tangent, inward → −n, binormal → n × tangent (the limb's frame is right-handed).
    return axisPoint_ + height * up_ + (partRadius(theta, height) + innerSide(t) - u) * n + w * n.cross(tangent);
}

std::optional<LimbWrap> wrapLimb(const std::vector<Vec3>& limb, const Vec3& junction, const std::vector<Vec3>& part,
                                 const Vec3& up, const WrapSide& side, const LimbWrapOptions& o) {
    if (limb.size() < 4 || part.size() < 4) return std::nullopt;
    const PrincipalAxes s = principalAxes(limb), b = principalAxes(part);
    if (!s.elongated(o.elongation)) return std::nullopt;
    const double junctionAlong = s.axis.dot(junction - s.centroid);
    if (std::abs(junctionAlong) < o.limbOffset * s.major) return std::nullopt;  // attached at its middle
    if (b.minor <= 0 || b.major > o.stoutness * b.minor) return std::nullopt;   // long or flat: not stout

    LimbWrap w;
    w.up_ = up.normalized();
    w.zeroDir_ = perpendicularTo(w.up_);
    w.quarterDir_ = w.up_.cross(w.zeroDir_);
    w.axisPoint_ = b.centroid - b.centroid.dot(w.up_) * w.up_;  // heights are measured along up from the origin
    auto angleOf = [&](const Vec3& v) { return std::atan2(v.dot(w.quarterDir_), v.dot(w.zeroDir_)); };

    // The part's outer radius per (angle, height) bin: the furthest point from the axis.
    w.heightMin_ = w.heightMax_ = part.front().dot(w.up_);
    for (const Vec3& p : part) w.heightMin_ = std::min(w.heightMin_, p.dot(w.up_)), w.heightMax_ = std::max(w.heightMax_, p.dot(w.up_));
    w.angleBins_ = std::max(o.angleBins, 4);
    w.heightBins_ = std::max(o.heightBins, 1);
    w.radius_.assign(static_cast<std::size_t>(w.angleBins_) * w.heightBins_, -1.0);
    const double span = std::max(w.heightMax_ - w.heightMin_, 1e-12);
    for (const Vec3& p : part) {
        const Vec3 q = without(p - b.centroid, w.up_);
        const double theta = angleOf(q);
        const int ai = std::clamp(static_cast<int>((theta / kTwoPi - std::floor(theta / kTwoPi)) * w.angleBins_), 0, w.angleBins_ - 1);
        const int hi = std::clamp(static_cast<int>((p.dot(w.up_) - w.heightMin_) / span * w.heightBins_), 0, w.heightBins_ - 1);
        double& r = w.radius_[static_cast<std::size_t>(hi) * w.angleBins_ + ai];
        r = std::max(r, q.norm());
    }
    std::vector<std::vector<double>> rows(w.heightBins_);
    for (int hi = 0; hi < w.heightBins_; ++hi) {
        rows[hi].assign(w.radius_.begin() + static_cast<long>(hi) * w.angleBins_, w.radius_.begin() + static_cast<long>(hi + 1) * w.angleBins_);
        fillRow(rows[hi], true);
    }
    for (int ai = 0; ai < w.angleBins_; ++ai) {
        std::vector<double> column(w.heightBins_);
        for (int hi = 0; hi < w.heightBins_; ++hi) column[hi] = rows[hi][ai];
        fillRow(column, false);
        for (int hi = 0; hi < w.heightBins_; ++hi) w.radius_[static_cast<std::size_t>(hi) * w.angleBins_ + ai] = std::max(column[hi], 0.0);
    }

    // The limb's frame: from its root (the junction) towards its free end.
    w.root_ = junction;
    w.along_ = junctionAlong > 0 ? Vec3(-s.axis) : s.axis;
    // Where round the part the root goes: on the body's side, else where the limb points away
    // from its body, else where its root already is, else the zero direction.
    const Vec3 bodyFlat = without(side.bodyDirection, w.up_), alongFlat = without(w.along_, w.up_),
               rootFlat = without(junction - b.centroid, w.up_);
    w.theta0_ = bodyFlat.norm() > 1e-9   ? angleOf(bodyFlat)
                : alongFlat.norm() > 0.3 ? angleOf(alongFlat)
                : rootFlat.norm() > 1e-9 ? angleOf(rootFlat)
                                         : 0.0;
    const Vec3 outward0 = std::cos(w.theta0_) * w.zeroDir_ + std::sin(w.theta0_) * w.quarterDir_;
    // The limb's side that goes onto the part: the one facing the axis, or its underside when
    // it points straight out (a tentacle lying on the ground wraps with its underside inwards).
    Vec3 inward = without(-outward0, w.along_);
    if (inward.norm() < 0.3) inward = without(-w.up_, w.along_);
    if (inward.norm() < 0.3) inward = perpendicularTo(w.along_);
    w.inward_ = inward.normalized();
    w.binormal_ = w.along_.cross(w.inward_);

    // The limb's length and its inner side along it.
    for (const Vec3& p : limb) w.length_ = std::max(w.length_, (p - junction).dot(w.along_));
    if (w.length_ <= 0) return std::nullopt;
    const int bins = std::max(o.lengthBins, 1);
    w.inner_.assign(bins, -1e300);
    for (const Vec3& p : limb) {
        const double t = (p - junction).dot(w.along_);
        const int i = std::clamp(static_cast<int>(t / w.length_ * bins), 0, bins - 1);
        w.inner_[i] = std::max(w.inner_[i], (p - junction).dot(w.inward_));
    }
    {
        std::vector<double> row(bins);
        for (int i = 0; i < bins; ++i) row[i] = w.inner_[i] > -1e299 ? std::max(w.inner_[i], 0.0) : -1.0;
        fillRow(row, false);
        for (int i = 0; i < bins; ++i) w.inner_[i] = std::max(row[i], 0.0);
    }

    // The path: from the root's height (within the part), turning towards the limb's side of
    // the mirror plane when it is one of a mirrored pair, else the way the limb already turns.
    w.height0_ = std::clamp(junction.dot(w.up_), w.heightMin_, w.heightMax_);
    const Vec3 round0 = w.up_.cross(outward0);
    double direction = 1;
    if (std::abs(round0.dot(side.mirrorNormal)) > 0.2)
        direction = round0.dot(side.mirrorNormal) > 0 ? 1 : -1;
    else if (std::abs(w.along_.dot(round0)) > 0.2)
        direction = w.along_.dot(round0) > 0 ? 1 : -1;
    double sine = std::clamp(w.along_.dot(w.up_), -0.95, 0.95), cosine = std::sqrt(1 - sine * sine);
    const double radius0 = w.partRadius(w.theta0_, w.height0_) + w.inner_.front();
    if (radius0 <= 1e-12) return std::nullopt;
    if (cosine * w.length_ / radius0 > o.maxTurn) {  // more than the longest turn: steeper
        cosine = o.maxTurn * radius0 / w.length_;
        sine = (sine > 0 ? 1 : -1) * std::sqrt(std::max(0.0, 1 - cosine * cosine));
    }
    w.turnPerLength_ = direction * cosine / radius0;
    w.risePerLength_ = sine;
    return w;
}

}  // namespace zm
