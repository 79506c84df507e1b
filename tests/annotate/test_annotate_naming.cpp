// Segment names and roles (annotate/SegmentNaming.h), the salience suggestion and VDR label
// transfer (annotate/LabelTransfer.h) of issue 16:
//  * the legs of the default horse, dog and cow (hand segmentation, their own skeleton) get
//    the library's own names — front/back and left/right — and the head is found;
//  * a real standing horse (benchmark 382, raw: SDF segmentation, MCF skeleton, estimated
//    up) gets all four leg names and a salient head from annotateShape, and a walking one
//    (387, whose feet all lie right of its centroid) a left and a right leg at each end;
//  * labels transferred onto the default chair from the other chairs agree with its hand
//    labels on most of the surface; leave-one-out over every default base is measured;
//  * a raw benchmark chair annotated as a base is a complete, consistent shape.
#include "TestData.h"

#include "annotate/AutoAnnotate.h"
#include "annotate/LabelTransfer.h"
#include "annotate/SegmentNaming.h"
#include "library/DefaultLibrary.h"
#include "shape/ShapeIO.h"
#include "shape/SidecarFiles.h"

#include <QtTest>
#include <QProcess>
#include <QTemporaryDir>

#include <set>

using namespace zm;

namespace {

std::set<std::string> namesOf(const Shape& s) {
    std::set<std::string> out;
    for (const auto& [id, info] : s.annotations.segments) out.insert(info.name);
    return out;
}

/// `shape` with names from nameSegments on its own segmentation and no labels.
Shape renamed(const Shape& shape, const Skeleton* skeleton) {
    Shape s = shape;
    const SegmentNames n = nameSegments(s.mesh, s.faceSegments, s.annotations.role, s.annotations.up, skeleton, s.annotations.category);
    for (auto& [id, info] : s.annotations.segments) {
        SegmentInfo fresh;
        fresh.name = n.names.count(id) ? n.names.at(id) : info.name;
        info = fresh;
    }
    s.annotations.faceOverrides.clear();
    return s;
}

}  // namespace

class TestAnnotateNaming : public QObject {
    Q_OBJECT
private slots:
    void quadrupedLegsOfTheDefaultLibrary_data() {
        QTest::addColumn<QString>("name");
        QTest::newRow("horse") << "horse";
        QTest::newRow("dog") << "dog";
        QTest::newRow("cow") << "cow";
    }
    void quadrupedLegsOfTheDefaultLibrary() {
        QFETCH(QString, name);
        const Shape s = makeDefaultShape(name.toStdString());
        QVERIFY(s.annotations.lbs.has_value());
        const SegmentNames n = nameSegments(s.mesh, s.faceSegments, ShapeRole::Animal, s.annotations.up,
                                            &s.annotations.lbs->skeleton, s.annotations.category);
        QCOMPARE(n.method, std::string("skeleton"));
        int legsRight = 0;
        for (const auto& [id, info] : s.annotations.segments) {
            const std::string got = n.names.count(id) ? n.names.at(id) : "(none)";
            qInfo("%s segment %d: library \"%s\", named \"%s\"", qPrintable(name), id, info.name.c_str(), got.c_str());
            if (roleWord(info.name) == "leg") legsRight += got == info.name;
        }
        QCOMPARE(legsRight, 4);
        QVERIFY(n.headSegment >= 0);
        QCOMPARE(s.annotations.segments.at(n.headSegment).name, std::string("head"));
    }

    void annotatingTwiceGivesTheSameRig() {
        // CGAL's mean curvature flow orders its edge collapses by pointer (CgalSkeleton.cpp):
        // before session 10 the same mesh gave a different skeleton on every `zoomorph
        // annotate` of the quality suite's real horse 388 (21–23 joints; three runs, three
        // skeletons), so the suite's real pairs changed from run to run. Two runs of the
        // command line, each a process of its own as the suite runs them, must write the
        // same skeleton and weights to the bit.
        ZM_REQUIRE_SHARED_DATA();
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QByteArray tgf[2], dmat[2];
        for (int run = 0; run < 2; ++run) {
            const QString sub = dir.filePath(QString::number(run));
            QVERIFY(QDir().mkpath(sub));
            QVERIFY(QFile::copy(QString::fromStdString(zmtest::sharedPath("benchmark/388.off")), sub + "/horse.off"));
            QVERIFY(QFile::copy(QString::fromStdString(zmtest::sharedPath("benchmark/388_0.seg")), sub + "/horse.seg"));
            QProcess p;
            p.start(ZM_ZOOMORPH, QStringList{"annotate", sub + "/horse.off", "--role", "animal", "--up", "+y",
                                             "--keep-segmentation", "--force"});
            QVERIFY(p.waitForFinished(600000));
            QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
            QFile a(sub + "/horse.tgf"), w(sub + "/horse-weights.dmat");
            QVERIFY(a.open(QIODevice::ReadOnly) && w.open(QIODevice::ReadOnly));
            tgf[run] = a.readAll();
            dmat[run] = w.readAll();
        }
        QVERIFY(!tgf[0].isEmpty());
        QCOMPARE(tgf[1], tgf[0]);
        QVERIFY(dmat[1] == dmat[0]);
    }

    void realStandingHorseGetsFourLegsAndASalientHead() {
        ZM_REQUIRE_SHARED_DATA();
        LoadedShape l = loadShape(zmtest::sharedPath("benchmark/382.off"));
        l.shape.faceSegments.clear();
        l.shape.annotations = ShapeAnnotations{};
        l.shape.annotations.role = ShapeRole::Animal;
        const AnnotateReport r = annotateShape(l.shape);
        const std::set<std::string> names = namesOf(l.shape);
        QString all;
        for (const std::string& n : names) all += QString::fromStdString(n) + QLatin1Char(' ');
        qInfo("382: up %s (confidence %.2f), %d segments, %s: %s", r.up.toString().c_str(), r.upright.confidence, r.segments,
              r.namingMethod.c_str(), qPrintable(all));
        QCOMPARE(r.up.toString(), std::string("+z"));  // a horse lying along the z axis of the file, standing
        QVERIFY(r.rigged);
        QCOMPARE(r.namingMethod, std::string("skeleton"));
        for (const char* leg : {"leg-front-left", "leg-front-right", "leg-back-left", "leg-back-right"})
            QVERIFY2(names.count(leg), leg);
        QVERIFY(names.count("head") && names.count("torso"));
        QCOMPARE(r.salientSuggested, std::vector<std::string>{"head"});
        int salient = 0;
        for (const auto& [id, info] : l.shape.annotations.segments) salient += info.salient;
        QCOMPARE(salient, 1);
    }

    void realWalkingHorseHasALeftAndARightLegAtEachEnd() {
        // Benchmark horse 387 walks: its feet lie right of the body's centroid, and with the
        // absolute side every leg of its human segmentation (annotator 0) was named "-right"
        // (front-right twice, back-right three times with the torso; session 18). Left and
        // right are now decided within each front or back pair. Its own segmentation is kept
        // (the SDF one merges a hind leg with the hips, a segmentation matter).
        ZM_REQUIRE_SHARED_DATA();
        LoadedShape l = loadShape(zmtest::sharedPath("benchmark/387.off"));
        l.shape.faceSegments = readSegmentation(zmtest::sharedPath("benchmark/387_0.seg"));
        l.shape.annotations = ShapeAnnotations{};
        l.shape.annotations.role = ShapeRole::Animal;
        AnnotateOptions o;
        o.segment = false;
        const AnnotateReport r = annotateShape(l.shape, o);
        const std::set<std::string> names = namesOf(l.shape);
        QString all;
        for (const std::string& n : names) all += QString::fromStdString(n) + QLatin1Char(' ');
        qInfo("387: up %s, %d segments, %s: %s", r.up.toString().c_str(), r.segments, r.namingMethod.c_str(), qPrintable(all));
        QCOMPARE(r.up.toString(), std::string("+y"));
        QCOMPARE(r.namingMethod, std::string("skeleton"));
        for (const char* leg : {"leg-front-left", "leg-front-right", "leg-back-left", "leg-back-right", "torso", "head"})
            QVERIFY2(names.count(leg), leg);
        for (const std::string& n : names) QVERIFY2(roleWord(n) != "leg" || n.find("-right-") == std::string::npos, n.c_str());
        for (const std::string& n : names) QVERIFY2(roleWord(n) != "leg" || n.find("-left-") == std::string::npos, n.c_str());
    }

    void labelTransferOntoTheDefaultChair() {
        const Shape chair = makeDefaultShape("chair");
        const Shape armchair = makeDefaultShape("armchair"), rocking = makeDefaultShape("rocking-chair");
        Shape target = renamed(chair, nullptr);
        const LabelTransferReport r = transferLabels(target, {&armchair, &rocking});
        const double agreement = labelAgreement(target, chair);
        qInfo("chair from armchair + rocking-chair: agreement %.3f of the area, %d overrides, %zu roles matched",
              agreement, r.faceOverrides, r.matched.size());
        QCOMPARE(r.references, 2);
        QVERIFY(agreement > 0.9);
        // The seat's top is Infinite Restricted, its underside is not (a per-face rule).
        QVERIFY(r.faceOverrides > 0);
    }

    void labelTransferLeaveOneOut() {
        // Every default base labelled from the other default bases of its category (all
        // other bases when it is alone in its category), names from nameSegments.
        std::vector<Shape> bases;
        for (const std::string& n : defaultLibraryNames())
            if (defaultLibraryRole(n) == ShapeRole::Base) bases.push_back(makeDefaultShape(n));
        double sum = 0, chairs = 0;
        int chairCount = 0;
        for (std::size_t i = 0; i < bases.size(); ++i) {
            std::vector<const Shape*> refs;
            for (std::size_t k = 0; k < bases.size(); ++k)
                if (k != i && bases[k].annotations.category == bases[i].annotations.category) refs.push_back(&bases[k]);
            if (refs.empty())
                for (std::size_t k = 0; k < bases.size(); ++k)
                    if (k != i) refs.push_back(&bases[k]);
            Shape target = renamed(bases[i], nullptr);
            transferLabels(target, refs);
            const double a = labelAgreement(target, bases[i]);
            qInfo("%-14s from %zu shape(s): agreement %.3f", bases[i].name.c_str(), refs.size(), a);
            sum += a;
            if (bases[i].annotations.category == "chair") chairs += a, ++chairCount;
        }
        const double mean = sum / static_cast<double>(bases.size());
        qInfo("leave-one-out label agreement over %zu default bases: %.3f; chairs %.3f", bases.size(), mean, chairs / chairCount);
        // Measured 0.51 overall, 0.89 for the three chairs: categories with one shape (mug,
        // vase, lamp, tricycle) have no same-category reference, and the cavity ("inside")
        // is not a segment of its own — see docs/library-and-kernel.md.
        QCOMPARE(chairCount, 3);
        QVERIFY(chairs / chairCount > 0.8);
        QVERIFY(mean > 0.45);
    }

    void rawBenchmarkChairBecomesACompleteBase() {
        ZM_REQUIRE_SHARED_DATA();
        LoadedShape l = loadShape(zmtest::sharedPath("benchmark/101.off"));
        l.shape.faceSegments.clear();
        l.shape.annotations = ShapeAnnotations{};
        l.shape.annotations.role = ShapeRole::Base;
        l.shape.annotations.category = "chair";
        const Shape chair = makeDefaultShape("chair"), armchair = makeDefaultShape("armchair");
        AnnotateOptions o;
        o.labelReferences = {&chair, &armchair};
        const AnnotateReport r = annotateShape(l.shape, o);
        const std::set<std::string> names = namesOf(l.shape);
        QCOMPARE(r.up.toString(), std::string("+y"));
        QVERIFY(names.count("seat"));
        int legs = 0;
        for (const std::string& n : names) legs += roleWord(n) == "leg";
        QVERIFY2(legs >= 4, qPrintable(QString::number(legs)));
        QCOMPARE(r.labels.references, 2);
        // The seat's top faces are restricted (nothing may sit on them), the legs free.
        int restricted = 0;
        for (int f = 0; f < l.shape.mesh.faceCount(); ++f) restricted += effectiveLabel(l.shape, f).zone == VdrLabel::Zone::Restricted;
        QVERIFY(restricted > 0 && restricted < l.shape.mesh.faceCount());
        QVERIFY(checkShapeConsistency(l.shape, "101").empty());
    }
};

QTEST_APPLESS_MAIN(TestAnnotateNaming)
#include "test_annotate_naming.moc"
