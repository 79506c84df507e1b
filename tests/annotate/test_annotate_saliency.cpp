// Mesh saliency (annotate/MeshSaliency.h, Lee et al. 2005):
//  * the cotangent mean curvature of a sphere of radius r is 1/r (signed: convex > 0);
//  * on a sphere with one bump the bump is the most salient place, the far side is not;
//  * on the raw benchmark horse 382 (shared data; its annotators' segmentation 382_0.seg,
//    named from the skeleton by annotateShape) the head is more salient than the torso,
//    per unit area. The other rigged benchmark fourlegs are measured and printed.
#include "annotate/AutoAnnotate.h"
#include "annotate/MeshSaliency.h"
#include "shape/ShapeIO.h"

#include "TestData.h"
#include "../vdr/VdrTestMeshes.h"

#include <QtTest>

#include <chrono>
#include <cmath>

using namespace zm;

namespace {
/// Mean saliency of the segments named `name` (area-weighted), or NaN.
double meanOfNamed(const Shape& s, const std::vector<std::pair<int, double>>& means, const std::string& name) {
    for (const auto& [id, m] : means)
        if (s.annotations.segments.count(id) && s.annotations.segments.at(id).name == name) return m;
    return std::nan("");
}
}  // namespace

class TestAnnotateSaliency : public QObject {
    Q_OBJECT

private slots:
    void meanCurvatureOfASphere() {
        const double r = 2.0;
        const TriangleMesh sphere = zmtest::uvSphere(96, 48, r);
        const std::vector<double> h = vertexMeanCurvature(sphere);
        // Away from the poles (the fan there is degenerate) H = 1/r within a few percent.
        int checked = 0;
        for (int v = 0; v < sphere.vertexCount(); ++v) {
            if (std::abs(sphere.vertices[v].z()) > 0.8 * r) continue;
            QVERIFY2(std::abs(h[v] * r - 1.0) < 0.03, qPrintable(QString::number(h[v] * r)));
            ++checked;
        }
        QVERIFY(checked > 1000);
    }

    void aBumpIsTheSalientPlace() {
        TriangleMesh m = zmtest::uvSphere(96, 48, 1.0);
        const Vec3 top(1, 0, 0);
        for (Vec3& p : m.vertices) {
            const double d = (p - top).norm();
            if (d < 0.25) p *= 1.0 + 0.15 * std::exp(-d * d / (2 * 0.08 * 0.08));
        }
        const std::vector<double> s = meshSaliency(m);
        double nearBump = 0, farSide = 0;
        int nb = 0, nf = 0;
        for (int v = 0; v < m.vertexCount(); ++v) {
            const Vec3 p = m.vertices[v].normalized();
            if ((p - top).norm() < 0.3) nearBump += s[v], ++nb;
            if (p.x() < -0.5 && std::abs(p.z()) < 0.8) farSide += s[v], ++nf;
        }
        QVERIFY(nb > 0 && nf > 0);
        nearBump /= nb, farSide /= nf;
        qInfo("bump: mean saliency %.3f near the bump, %.3f on the far side", nearBump, farSide);
        QVERIFY(nearBump > 4 * farSide);
        const int peak = static_cast<int>(std::max_element(s.begin(), s.end()) - s.begin());
        QVERIFY((m.vertices[peak].normalized() - top).norm() < 0.35);
    }

    void headOfARealHorseIsMoreSalientThanItsTorso() {
        ZM_REQUIRE_SHARED_DATA();
        for (const char* id : {"382", "381", "385", "387", "388", "390"}) {
            LoadedShape l = loadShape(zmtest::sharedPath(QStringLiteral("benchmark/%1.off").arg(QLatin1String(id))));
            QVERIFY(l.shape.segmented());  // N_0.seg, the first annotator's segmentation
            AnnotateOptions o;
            o.role = ShapeRole::Animal;
            o.segment = false;  // name the annotator's segments (from the skeleton)
            const AnnotateReport r = annotateShape(l.shape, o);
            const auto t0 = std::chrono::steady_clock::now();
            const std::vector<double> s = meshSaliency(l.shape.mesh);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const auto means = segmentMeans(l.shape.mesh, l.shape.faceSegments, s);
            QString line;
            for (const auto& [sid, m] : means)
                line += QStringLiteral("%1 %2, ").arg(QString::fromStdString(l.shape.annotations.segments.at(sid).name)).arg(m, 0, 'f', 3);
            const double head = meanOfNamed(l.shape, means, "head"), torso = meanOfNamed(l.shape, means, "torso");
            qInfo("%s (%d vertices, %.2f s, naming %s): head %.3f, torso %.3f; %s", id, l.shape.mesh.vertexCount(), seconds,
                  r.namingMethod.c_str(), head, torso, qPrintable(line));
            if (std::string(id) == "382") {
                QVERIFY2(!std::isnan(head) && !std::isnan(torso), "382: no head or no torso named");
                QVERIFY2(head > torso, qPrintable(QStringLiteral("382: head %1 <= torso %2").arg(head).arg(torso)));
            }
        }
    }
};

QTEST_APPLESS_MAIN(TestAnnotateSaliency)
#include "test_annotate_saliency.moc"
