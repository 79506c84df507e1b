// The embedded default library: every shape is watertight, segmented, annotated,
// deterministic; the SDF mesher is accurate on a sphere; containers are really hollow.
#include "core/Error.h"
#include "geometry/MeshTopology.h"
#include "geometry/MeshValidation.h"
#include "library/DefaultLibrary.h"
#include "vdr/TriangleClosestPoint.h"
#include "volume/SdfMesher.h"

#include <QElapsedTimer>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <numbers>

using zm::Shape;
using zm::TriangleMesh;
using zm::Vec3;

namespace {

const Shape& cachedShape(const std::string& name) {
    static std::map<std::string, Shape> cache;
    auto it = cache.find(name);
    if (it == cache.end()) it = cache.emplace(name, zm::makeDefaultShape(name)).first;
    return it->second;
}

/// FNV-1a over the raw bytes of the vertex coordinates and face indices.
std::uint64_t meshHash(const TriangleMesh& mesh) {
    std::uint64_t h = 1469598103934665603ULL;
    const auto mix = [&h](const void* data, std::size_t n) {
        const auto* bytes = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) h = (h ^ bytes[i]) * 1099511628211ULL;
    };
    for (const Vec3& v : mesh.vertices) mix(v.data(), 3 * sizeof(double));
    for (const zm::Tri& t : mesh.faces) mix(t.data(), 3 * sizeof(int));
    return h;
}

/// Ray/triangle crossings along origin + t dir, t > 0 (Moller-Trumbore).
int rayCrossings(const TriangleMesh& mesh, const Vec3& origin, const Vec3& dir) {
    int count = 0;
    for (const zm::Tri& t : mesh.faces) {
        const Vec3& a = mesh.vertices[t[0]];
        const Vec3 e1 = mesh.vertices[t[1]] - a, e2 = mesh.vertices[t[2]] - a;
        const Vec3 p = dir.cross(e2);
        const double det = e1.dot(p);
        if (std::abs(det) < 1e-18) continue;
        const Vec3 s = origin - a;
        const double u = s.dot(p) / det;
        if (u < 0 || u > 1) continue;
        const Vec3 q = s.cross(e1);
        const double v = dir.dot(q) / det;
        if (v < 0 || u + v > 1) continue;
        if (e2.dot(q) / det > 0) ++count;
    }
    return count;
}

/// Distance from p to triangle (a, b, c) (vdr/TriangleClosestPoint.h).
double pointTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    return (p - zm::closestPointOnTriangle(p, a, b, c).point).norm();
}

/// Whether the skeleton has legs on the left and the right (by joint names).
bool hasLegs(const zm::Skeleton& k) {
    bool left = false, right = false;
    for (const std::string& n : k.jointNames) {
        left = left || (n.rfind("leg-", 0) == 0 && n.find("left") != std::string::npos);
        right = right || (n.rfind("leg-", 0) == 0 && n.find("right") != std::string::npos);
    }
    return left && right;
}

void addNameRows(bool bases, bool animals) {
    QTest::addColumn<QString>("name");
    for (const std::string& n : zm::defaultLibraryNames()) {
        const bool isAnimal = cachedShape(n).annotations.role == zm::ShapeRole::Animal;
        if ((isAnimal && animals) || (!isAnimal && bases)) QTest::newRow(n.c_str()) << QString::fromStdString(n);
    }
}

}  // namespace

class TestDefaultLibrary : public QObject {
    Q_OBJECT

private slots:
    void generatesAllQuickly() {
        QElapsedTimer timer;
        timer.start();
        for (const std::string& n : zm::defaultLibraryNames()) {
            QElapsedTimer one;
            one.start();
            const Shape& s = cachedShape(n);
            qInfo("%-14s %6d faces %6d vertices %2zu segments %5lld ms  hash %016llx", n.c_str(), s.mesh.faceCount(),
                  s.mesh.vertexCount(), s.annotations.segments.size(), static_cast<long long>(one.elapsed()),
                  static_cast<unsigned long long>(meshHash(s.mesh)));
        }
        qInfo("all default shapes generated in %lld ms", static_cast<long long>(timer.elapsed()));
    }

    void namesAndLookup() {
        const std::vector<std::string> names = zm::defaultLibraryNames();
        const std::vector<std::string> expected = {"chair", "armchair", "rocking-chair", "stool", "table",
                                                   "mug",   "vase",     "lamp",          "tricycle", "horse",
                                                   "cow",   "dog",      "octopus",       "dolphin",  "bird"};
        QCOMPARE(names, expected);
        for (const std::string& n : names) QVERIFY(zm::isDefaultLibraryName(n));
        QVERIFY(!zm::isDefaultLibraryName("unicorn"));
        QVERIFY(!zm::isDefaultLibraryName(""));
        // Bases first, then animals; the role is known without building.
        bool seenAnimal = false;
        for (const std::string& n : names) {
            const bool animal = cachedShape(n).annotations.role == zm::ShapeRole::Animal;
            QVERIFY2(animal || !seenAnimal, n.c_str());
            QVERIFY(zm::defaultLibraryRole(n) == cachedShape(n).annotations.role);
            seenAnimal = seenAnimal || animal;
        }
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, zm::defaultLibraryRole("unicorn"));
    }

    void unknownNameThrows() {
        try {
            zm::makeDefaultShape("unicorn");
            QFAIL("no exception");
        } catch (const zm::UsageError& e) {
            const std::string what = e.what();
            QVERIFY(what.find("unknown default-library shape 'unicorn'") != std::string::npos);
            QVERIFY(what.find("chair") != std::string::npos);
        }
    }

    void mesherSphere() {
        const double r = 0.5;
        const auto sdf = [r](const Vec3& p) { return p.norm() - r; };
        const Eigen::AlignedBox3d box(Vec3::Constant(-r), Vec3::Constant(r));
        const TriangleMesh mesh = zm::meshSignedDistance(sdf, box, 0.02);
        const zm::TopologyReport t = zm::analyzeTopology(mesh);
        QVERIFY(t.watertight());
        QCOMPARE(t.components, 1);
        const double volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
        const double area = 4.0 * std::numbers::pi * r * r;
        qInfo("sphere: %d faces, volume error %.3f %%, area error %.3f %%", mesh.faceCount(),
              100 * (mesh.signedVolume() / volume - 1), 100 * (mesh.surfaceArea() / area - 1));
        QVERIFY(std::abs(mesh.signedVolume() / volume - 1) < 0.02);
        QVERIFY(std::abs(mesh.surfaceArea() / area - 1) < 0.03);
        for (const Vec3& v : mesh.vertices) QVERIFY(std::abs(v.norm() - r) < 0.02);

        // Projection puts the vertices on the surface and keeps the connectivity.
        TriangleMesh projected = mesh;
        zm::projectToZeroSet(projected, sdf, 0.01);
        for (const Vec3& v : projected.vertices) QVERIFY(std::abs(v.norm() - r) < 1e-9);
        QVERIFY(projected.faces == mesh.faces);
        QVERIFY(std::abs(projected.signedVolume() / volume - 1) < 0.005);
    }

    void mesherRejectsBadInput() {
        const auto sdf = [](const Vec3& p) { return p.norm() - 1; };
        const Eigen::AlignedBox3d box(Vec3::Constant(-1), Vec3::Constant(1));
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, zm::meshSignedDistance(sdf, box, 0.0));
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, zm::meshSignedDistance(sdf, box, 1e-5));
    }

    void watertight_data() { addNameRows(true, true); }
    void watertight() {
        QFETCH(QString, name);
        const Shape& s = cachedShape(name.toStdString());
        const zm::TopologyReport t = zm::analyzeTopology(s.mesh);
        QVERIFY(t.closed());
        QVERIFY(t.manifold());
        QVERIFY(t.oriented());
        QCOMPARE(t.components, 1);
        QCOMPARE(t.unreferencedVertices, 0);
        QVERIFY(s.mesh.signedVolume() > 0);
        QVERIFY2(s.mesh.faceCount() >= 2000 && s.mesh.faceCount() <= 60000,
                 qPrintable(QString::number(s.mesh.faceCount())));
        for (const Vec3& v : s.mesh.vertices) QVERIFY(v.allFinite());
        // Nothing a loader would repair: no degenerate or duplicate faces.
        const zm::MeshValidation validation = zm::validateMesh(s.mesh);
        QCOMPARE(validation.degenerateFaces, 0);
        QCOMPARE(validation.duplicateFaces, 0);
        QVERIFY(!validation.hasErrors());
        QVERIFY(std::abs(s.mesh.bounds().min().y()) < 1e-9);  // rests on the ground
    }

    void segmented_data() { addNameRows(true, true); }
    void segmented() {
        QFETCH(QString, name);
        const Shape& s = cachedShape(name.toStdString());
        QCOMPARE(static_cast<int>(s.faceSegments.size()), s.mesh.faceCount());
        const std::vector<int> ids = s.segmentIds();
        QVERIFY(ids.size() >= 2);
        for (int i = 0; i < static_cast<int>(ids.size()); ++i) QCOMPARE(ids[i], i);  // contiguous 0..k-1
        QCOMPARE(s.annotations.segments.size(), ids.size());
        for (int id : ids) {
            const auto it = s.annotations.segments.find(id);
            QVERIFY(it != s.annotations.segments.end());
            QVERIFY(!it->second.name.empty());
        }
        for (const auto& [face, o] : s.annotations.faceOverrides) QVERIFY(face >= 0 && face < s.mesh.faceCount());
        for (const auto& group : s.annotations.constraints.sharedTransformGroups)
            for (int id : group) QVERIFY(s.annotations.segments.count(id));
        for (const auto& e : s.annotations.constraints.equalScales) {
            for (int id : e.segments) QVERIFY(s.annotations.segments.count(id));
            for (int axis : e.axes) QVERIFY(axis >= 0 && axis <= 2);
        }
    }

    void annotated_data() { addNameRows(true, true); }
    void annotated() {
        QFETCH(QString, name);
        const Shape& s = cachedShape(name.toStdString());
        const zm::ShapeAnnotations& a = s.annotations;
        QCOMPARE(a.name, name.toStdString());
        QCOMPARE(s.name, name.toStdString());
        QVERIFY(!a.category.empty());
        QVERIFY(!a.tags.empty());
        QVERIFY(a.up == (zm::UpAxis{1, 1}));
        if (a.role == zm::ShapeRole::Base) {
            QVERIFY(!a.lbs);
            QVERIFY(!a.constraints.empty());
            const bool restricted = std::any_of(a.segments.begin(), a.segments.end(), [](const auto& kv) {
                return kv.second.vdr.zone == zm::VdrLabel::Zone::Restricted;
            });
            QVERIFY(restricted);
        } else {
            const bool salient =
                std::any_of(a.segments.begin(), a.segments.end(), [](const auto& kv) { return kv.second.salient; });
            QVERIFY(salient);
            QVERIFY(a.faceOverrides.empty());
        }
    }

    void animalSkinning_data() { addNameRows(false, true); }
    void animalSkinning() {
        QFETCH(QString, name);
        const Shape& s = cachedShape(name.toStdString());
        QVERIFY(s.annotations.lbs.has_value());
        const zm::LbsDeformerSpec& lbs = *s.annotations.lbs;
        const zm::Skeleton& k = lbs.skeleton;
        QVERIFY(k.jointCount() >= 5);
        QCOMPARE(static_cast<int>(k.jointNames.size()), k.jointCount());
        // A tree: every joint but one root has exactly one incoming bone.
        std::vector<int> incoming(k.jointCount(), 0);
        for (const zm::Bone& b : k.bones) {
            QVERIFY(b.parent >= 0 && b.parent < k.jointCount());
            QVERIFY(b.child >= 0 && b.child < k.jointCount());
            ++incoming[b.child];
        }
        QCOMPARE(static_cast<int>(std::count(incoming.begin(), incoming.end(), 0)), 1);
        QCOMPARE(static_cast<int>(std::count(incoming.begin(), incoming.end(), 1)), k.jointCount() - 1);
        QCOMPARE(k.boneCount(), k.jointCount() - 1);
        // Joints lie within the animal's bounds.
        Eigen::AlignedBox3d box = s.mesh.bounds();
        box.extend(box.min() - Vec3::Constant(1e-6)).extend(box.max() + Vec3::Constant(1e-6));
        for (const Vec3& j : k.joints) QVERIFY(box.contains(j));

        const zm::SkinningWeights& w = lbs.weights;
        QCOMPARE(static_cast<int>(w.rows()), s.mesh.vertexCount());
        QCOMPARE(static_cast<int>(w.cols()), k.boneCount());
        QVERIFY(w.allFinite());
        QVERIFY(w.minCoeff() >= 0);
        for (int v = 0; v < w.rows(); ++v) QVERIFY(std::abs(w.row(v).sum() - 1.0) < 1e-9);
        // Every bone drives something (bones inside the body share their vertices).
        for (int b = 0; b < w.cols(); ++b) QVERIFY(w.col(b).maxCoeff() > 0.1);
        // Limbs are not pulled by other limbs: the lower legs on the left (+x) have no
        // weight at all on right-side bones; a tentacle's outer half has none on the
        // other tentacles.
        const double height = s.mesh.bounds().sizes().y();
        const auto boneName = [&](int b) { return k.jointNames[k.bones[b].child]; };
        int checked = 0;
        for (int v = 0; v < w.rows(); ++v) {
            const Vec3& p = s.mesh.vertices[v];
            int dominant = 0;
            w.row(v).maxCoeff(&dominant);
            const std::string own = boneName(dominant);
            if (hasLegs(k) && p.x() > 0.03 && p.y() < 0.25 * height) {
                for (int b = 0; b < w.cols(); ++b)
                    if (boneName(b).find("right") != std::string::npos) QCOMPARE(w(v, b), 0.0);
                ++checked;
            }
            if (own.rfind("tentacle-", 0) == 0 && own.back() >= '3') {
                const std::string prefix = own.substr(0, own.rfind('-') + 1);  // "tentacle-i-"
                for (int b = 0; b < w.cols(); ++b)
                    if (boneName(b).rfind("tentacle-", 0) == 0 && boneName(b).rfind(prefix, 0) != 0)
                        QCOMPARE(w(v, b), 0.0);
                ++checked;
            }
        }
        if (hasLegs(k) || name == "octopus") QVERIFY(checked > 100);
    }

    void deterministic_data() { addNameRows(true, true); }
    void deterministic() {
        QFETCH(QString, name);
        const Shape& first = cachedShape(name.toStdString());
        const Shape again = zm::makeDefaultShape(name.toStdString());
        QCOMPARE(meshHash(again.mesh), meshHash(first.mesh));
        QVERIFY(again.faceSegments == first.faceSegments);
        if (first.annotations.lbs) QVERIFY(again.annotations.lbs->weights == first.annotations.lbs->weights);
    }

    void chairSeatIsInfiniteRestricted() {
        for (const char* name : {"chair", "armchair", "rocking-chair", "stool"}) {
            const Shape& s = cachedShape(name);
            int seat = -1;
            for (const auto& [id, info] : s.annotations.segments)
                if (info.name == "seat") seat = id;
            QVERIFY2(seat >= 0, name);
            const zm::VdrLabel label = s.annotations.segments.at(seat).vdr;
            QCOMPARE(label.zone, zm::VdrLabel::Zone::Restricted);
            QVERIFY(label.infinite());
            // The seat's top faces carry that label; its underside is free.
            int top = 0, under = 0;
            for (int f = 0; f < s.mesh.faceCount(); ++f) {
                if (s.faceSegments[f] != seat) continue;
                const double ny = s.mesh.faceNormal(f).y();
                if (ny > 0.95) {
                    QVERIFY(s.faceLabel(f) == label);
                    ++top;
                } else if (ny < -0.95) {
                    QCOMPARE(s.faceLabel(f).zone, zm::VdrLabel::Zone::Free);
                    ++under;
                }
            }
            QVERIFY(top > 50);
            QVERIFY(under > 50);
        }
    }

    void containerCavity_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<double>("height");  // where to probe the cavity, on the axis
        QTest::addColumn<double>("wall");    // a radius inside the wall at that height
        QTest::newRow("mug") << QStringLiteral("mug") << 0.06 << 0.041;
        QTest::newRow("vase") << QStringLiteral("vase") << 0.12 << 0.115;
    }
    void containerCavity() {
        QFETCH(QString, name);
        QFETCH(double, height);
        QFETCH(double, wall);
        const Shape& s = cachedShape(name.toStdString());
        const TriangleMesh& m = s.mesh;
        const Vec3 centre(0, height, 0);
        // Outside the solid: even crossings, upwards through the opening and sideways
        // through the wall; a point in the wall is inside (odd).
        QCOMPARE(rayCrossings(m, centre, Vec3(0.013, 1, 0.021).normalized()) % 2, 0);
        QCOMPARE(rayCrossings(m, centre, Vec3(-1, 0.031, 0.017).normalized()) % 2, 0);
        QVERIFY(rayCrossings(m, centre, Vec3(0.013, 1, 0.021).normalized()) == 0);  // open at the top
        QCOMPARE(rayCrossings(m, Vec3(-wall, height, 0), Vec3(-1, 0.031, 0.017).normalized()) % 2, 1);

        // The faces nearest the cavity's centre are restricted (the liquid's room).
        std::vector<std::pair<double, int>> nearest;
        for (int f = 0; f < m.faceCount(); ++f) {
            const zm::Tri& t = m.faces[f];
            nearest.emplace_back(pointTriangleDistance(centre, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]), f);
        }
        std::partial_sort(nearest.begin(), nearest.begin() + 50, nearest.end());
        for (int i = 0; i < 50; ++i) {
            const zm::VdrLabel label = s.faceLabel(nearest[i].second);
            QCOMPARE(label.zone, zm::VdrLabel::Zone::Restricted);
            QVERIFY(label.infinite());
        }
    }

    void tricycleWheelsFiniteRestricted() {
        const Shape& s = cachedShape("tricycle");
        int wheels = 0;
        for (const auto& [id, info] : s.annotations.segments)
            if (info.name.rfind("wheel", 0) == 0) {
                ++wheels;
                QCOMPARE(info.vdr.zone, zm::VdrLabel::Zone::Restricted);
                QVERIFY(!info.vdr.infinite());
            }
        QCOMPARE(wheels, 3);
    }
};

QTEST_GUILESS_MAIN(TestDefaultLibrary)
#include "test_default_library.moc"
