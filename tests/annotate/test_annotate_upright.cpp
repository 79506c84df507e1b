// The upright suggestion of issue 16 (annotate/UprightEstimate.h): the mirror-plane cue on
// a default-library animal, the listed failure cases on real benchmark meshes (standing
// quadrupeds, flying birds, fish, seated teddies, airplanes; up axes from manifest.csv or,
// for the "?" models, tests/data/upright-by-eye.csv), and the accuracy on the 72 models
// whose up the benchmark's manifest gives (target ≥ 68; 61 before the new cues).
#include "TestData.h"

#include "annotate/AnimalSkeleton.h"
#include "annotate/ReflectiveSymmetry.h"
#include "annotate/UprightEstimate.h"
#include "catalog/Manifest.h"
#include "core/Error.h"
#include "library/DefaultLibrary.h"
#include "shape/ShapeIO.h"

#include <QtTest>

using namespace zm;

namespace {

UprightEstimate estimateFor(const std::string& id, ShapeRole role) {
    ShapeLoadOptions o;
    o.discoverSidecars = false;
    const LoadedShape s = loadShape(zmtest::sharedPath(QString::fromStdString("benchmark/" + id + ".off")), o);
    UprightHints hints;
    if (role == ShapeRole::Animal) hints.skeletonEnds = skeletonEndsForUpright(s.shape.mesh);
    return estimateUpright(s.shape.mesh, hints);
}

Manifest truthTable() {
    Manifest all = readManifest(zmtest::sharedPath("benchmark/manifest.csv"));
    for (const auto& [id, e] : readManifest(zmtest::testDataPath("upright-by-eye.csv"))) all[id] = e;
    return all;
}

}  // namespace

class TestAnnotateUpright : public QObject {
    Q_OBJECT
private slots:
    void mirrorPlaneOfADefaultAnimal() {
        // The default dog is modelled symmetric about x = 0 (left-right) with +y up.
        const Shape dog = makeDefaultShape("dog");
        const std::array<double, 3> a = axisPlaneAsymmetry(dog.mesh);
        qInfo("dog asymmetry x %.4f y %.4f z %.4f", a[0], a[1], a[2]);
        QVERIFY(a[0] < 0.01);
        QVERIFY(a[0] < a[1] / 3 && a[0] < a[2] / 3);
        const UprightEstimate e = estimateUpright(dog.mesh);
        QVERIFY(e.candidates[0].mirrorNormal > 0.6);  // +x is the mirror normal
        QCOMPARE(e.up, (UpAxis{1, 1}));
        QVERIFY(e.confidence > 0.5 && e.confidence <= 1.0);
        QVERIFY_THROWS_EXCEPTION(InputError, estimateUpright(TriangleMesh{}));
    }

    void listedFailureCases_data() {
        QTest::addColumn<QString>("id");
        // Issue 16's failure cases, each fixed by the new cues (before: the commented result).
        QTest::newRow("standing horse 382") << "382";    // was -x
        QTest::newRow("standing cow 383") << "383";
        QTest::newRow("flying bird 242") << "242";
        QTest::newRow("flying bird 246") << "246";      // was -y
        QTest::newRow("flying bird 249") << "249";      // was +z
        QTest::newRow("fish 228") << "228";             // was -z
        QTest::newRow("fish 229") << "229";
        QTest::newRow("fish 230") << "230";             // was -y
        QTest::newRow("seated teddy 168") << "168";     // was -x
        QTest::newRow("seated teddy 164") << "164";
        QTest::newRow("airplane 64") << "64";           // was -y
        QTest::newRow("airplane 65") << "65";           // was +x
        QTest::newRow("airplane 69") << "69";           // was -x
        QTest::newRow("airplane 70") << "70";           // was +y
        QTest::newRow("ant 81") << "81";                // was -z
        QTest::newRow("cup 23") << "23";                // was -y (upside down)
    }
    void listedFailureCases() {
        ZM_REQUIRE_SHARED_DATA();
        QFETCH(QString, id);
        const Manifest truth = truthTable();
        const auto& e = truth.at(id.toStdString());
        QVERIFY(e.up);
        const UprightEstimate est = estimateFor(id.toStdString(), e.role);
        qInfo("%s %s: %s for %s, confidence %.2f", qPrintable(id), e.category.c_str(), est.up.toString().c_str(),
              e.up->toString().c_str(), est.confidence);
        QCOMPARE(est.up.toString(), e.up->toString());
    }

    void accuracyOnTheBenchmark() {
        ZM_REQUIRE_SHARED_DATA();
        // The 72 models with a known up (61 right before; docs/library-and-kernel.md).
        const Manifest manifest = readManifest(zmtest::sharedPath("benchmark/manifest.csv"));
        int right = 0, total = 0, confidentWrong = 0;
        for (const auto& [id, e] : manifest) {
            if (!e.up) continue;
            const UprightEstimate est = estimateFor(id, e.role);
            const bool ok = est.up == *e.up;
            right += ok, ++total;
            if (!ok) qInfo("miss %s (%s): %s for %s, confidence %.2f", id.c_str(), e.category.c_str(),
                           est.up.toString().c_str(), e.up->toString().c_str(), est.confidence);
            confidentWrong += !ok && est.confidence > 0.9;
        }
        qInfo("upright: %d of %d right", right, total);
        QCOMPARE(total, 72);
        QVERIFY2(right >= 68, qPrintable(QString::number(right)));
    }
};

QTEST_APPLESS_MAIN(TestAnnotateUpright)
#include "test_annotate_upright.moc"
