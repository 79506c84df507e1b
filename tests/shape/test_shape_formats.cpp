// The shape's sidecar formats: .seg, .tgf, .dmat, .shape.json (round trips and a
// corpus of malformed files with the messages users must see), whole-shape save/load,
// and reorientation.
#include "ShapeFixtures.h"
#include "TestData.h"

#include "core/Error.h"
#include "shape/AnnotationsJson.h"
#include "shape/Reorient.h"
#include "shape/ShapeIO.h"
#include "shape/SidecarFiles.h"

#include <QTemporaryDir>

#include <fstream>

using namespace zm;

namespace {

void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

const char* kValidJson = R"({
  "format": "zoomorph-shape", "version": 1, "name": "cube", "role": "base", "up": "+y",
  "segments": { "0": {"name": "body", "vdr": {"zone": "free", "distance": 0.25}, "salient": false},
                "1": {"name": "seat", "vdr": {"zone": "restricted", "distance": "inf"}} },
  "x-editor": {"anything": true}
})";

}  // namespace

class TestShapeFormats : public QObject {
    Q_OBJECT
private slots:
    void segmentationRoundTrip() {
        QTemporaryDir dir;
        const std::string p = (dir.path() + "/a.seg").toStdString();
        writeSegmentation(p, {3, 1, 4, 1, 5});
        QCOMPARE(readSegmentation(p), (std::vector<int>{3, 1, 4, 1, 5}));
    }

    void tgfAndDmatRoundTrip() {
        QTemporaryDir dir;
        Skeleton s;
        s.joints = {Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(0.1, 2, 1.0 / 3.0)};
        s.bones = {{0, 1}, {1, 2}};
        writeTgf((dir.path() + "/s.tgf").toStdString(), s);
        const Skeleton r = readTgf((dir.path() + "/s.tgf").toStdString());
        QCOMPARE(r.jointCount(), 3);
        QCOMPARE(r.boneCount(), 2);
        QCOMPARE(r.joints[2], s.joints[2]);  // shortest round-trip representation: exact
        QCOMPARE(r.bones[1].child, 2);
        Eigen::MatrixXd W(3, 2);
        W << 1, 0, 0.5, 0.5, 1.0 / 3.0, 2.0 / 3.0;
        writeDmat((dir.path() + "/w.dmat").toStdString(), W);
        QCOMPARE(readDmat((dir.path() + "/w.dmat").toStdString()), W);
    }

    void annotationsRoundTrip() {
        const Shape cube = zmtest::annotatedCube();
        const std::string text = annotationsToJson(cube.annotations);
        const ShapeAnnotations back = parseAnnotationsJson(text, "mem.json", ".");
        QCOMPARE(back.segments.size(), std::size_t(2));
        QVERIFY(back.segments.at(0) == cube.annotations.segments.at(0));
        QVERIFY(back.segments.at(1) == cube.annotations.segments.at(1));
        QVERIFY(back.faceOverrides.at(4) == cube.annotations.faceOverrides.at(4));
        QVERIFY(back.constraints == cube.annotations.constraints);
        QCOMPARE(back.category, std::string("test"));
        QVERIFY(back.up == UpAxis{});
    }

    void extensionKeysAreIgnored() {
        const ShapeAnnotations a = parseAnnotationsJson(kValidJson, "ok.json", ".");
        QCOMPARE(a.segments.at(1).name, std::string("seat"));
        QVERIFY(a.segments.at(1).vdr.infinite());
        QCOMPARE(a.segments.at(1).vdr.alpha(), -1);
    }

    void malformedAnnotations_data() {
        QTest::addColumn<QString>("json");
        QTest::addColumn<QString>("expected");
        QTest::newRow("not json") << "{\"role\": " << "invalid JSON";
        // nlohmann throws out_of_range, not parse_error, for these (found by fuzz_shape_json).
        QTest::newRow("number overflow") << R"({"role": "base", "x-big": 1e999})" << "invalid JSON";
        QTest::newRow("no role") << "{}" << "missing required key \"role\"";
        QTest::newRow("bad role") << R"({"role": "vehicle"})" << "role: invalid role 'vehicle'";
        QTest::newRow("unknown key") << R"({"role": "base", "colour": 1})" << "unknown key \"colour\"";
        QTest::newRow("unknown nested key")
            << R"({"role": "base", "segments": {"0": {"nmae": "seat"}}})" << "segments.0: unknown key \"nmae\"";
        QTest::newRow("segment key not int")
            << R"({"role": "base", "segments": {"seat": {}}})" << "key \"seat\" is not a non-negative integer";
        QTest::newRow("bad zone")
            << R"({"role": "base", "segments": {"0": {"vdr": {"zone": "maybe", "distance": 1}}}})"
            << "segments.0.vdr.zone: expected \"free\" or \"restricted\"";
        QTest::newRow("negative distance")
            << R"({"role": "base", "segments": {"0": {"vdr": {"zone": "free", "distance": -2}}}})"
            << "segments.0.vdr.distance: expected a positive number or \"inf\"";
        QTest::newRow("salient not bool")
            << R"({"role": "base", "segments": {"0": {"salient": "yes"}}})" << "segments.0.salient: expected true or false";
        QTest::newRow("bad up") << R"({"role": "base", "up": "north"})" << "up: invalid up axis 'north'";
        QTest::newRow("future version") << R"({"role": "base", "version": 99})" << "version 99 is newer";
        // Since SDK 1.3 any id-like type is a plugin deformer's block (test_plugin_deformer); a
        // type that cannot be an id is refused.
        QTest::newRow("bad deformer")
            << R"({"role": "animal", "deformer": {"type": "no such"}})"
            << "deformer.type: expected \"lbs\", \"ffd\" or a plugin's deformer id";
        QTest::newRow("ffd lattice")
            << R"({"role": "animal", "deformer": {"type": "ffd", "lattice": [1, 4, 4]}})" << "each between 2 and 64";
        QTest::newRow("bone out of range")
            << R"({"role": "animal", "deformer": {"type": "lbs", "joints": [[0,0,0],[0,1,0]], "bones": [[0, 5]]}})"
            << "deformer.bones[0]: expected [parent, child]";
        QTest::newRow("equal scale axis")
            << R"({"role": "base", "constraints": {"equalScale": [{"segments": [0], "axes": ["w"]}]}})"
            << "constraints.equalScale[0].axes[0]: expected \"x\", \"y\" or \"z\"";
    }
    void malformedAnnotations() {
        QFETCH(QString, json);
        QFETCH(QString, expected);
        try {
            parseAnnotationsJson(json.toStdString(), "bad.shape.json", ".");
            QFAIL("accepted malformed annotations");
        } catch (const InputError& e) {
            const QString what = QString::fromStdString(e.what());
            QVERIFY2(what.startsWith("bad.shape.json: "), qPrintable(what));
            QVERIFY2(what.contains(expected), qPrintable(what));
        }
    }

    void malformedSidecars_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("content");
        QTest::addColumn<QString>("expected");
        QTest::newRow("seg word") << "a.seg" << "0\n1\nseat\n" << "line 3: expected one integer";
        QTest::newRow("seg negative") << "a.seg" << "0\n-1\n" << "line 2: negative segment id";
        QTest::newRow("seg empty") << "a.seg" << "\n" << "segmentation file is empty";
        QTest::newRow("tgf bone range") << "a.tgf" << "1 0 0 0\n2 0 1 0\n#\n1 3\n#\n" << "line 4: bone 1 3 refers to a joint outside 1..2";
        QTest::newRow("tgf nan") << "a.tgf" << "1 nan 0 0\n#\n" << "non-finite";
        QTest::newRow("tgf no joints") << "a.tgf" << "#\n#\n" << "skeleton has no joints";
        QTest::newRow("dmat short") << "a.dmat" << "2 3\n1 2 3\n" << "expected 6 values";
        QTest::newRow("dmat huge") << "a.dmat" << "100000 100000\n1\n" << "file is too short";
        QTest::newRow("dmat header") << "a.dmat" << "two three\n" << "header must be two non-negative integers";
    }
    void malformedSidecars() {
        QFETCH(QString, file);
        QFETCH(QString, content);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        const std::string path = (dir.path() + "/" + file).toStdString();
        writeText(path, content.toStdString());
        try {
            if (file.endsWith(".seg")) readSegmentation(path);
            else if (file.endsWith(".tgf")) readTgf(path);
            else readDmat(path);
            QFAIL("accepted a malformed file");
        } catch (const InputError& e) {
            const QString what = QString::fromStdString(e.what());
            QVERIFY2(what.startsWith(QString::fromStdString(path)), qPrintable(what));
            QVERIFY2(what.contains(expected), qPrintable(what));
        }
    }

    void dmatWithAnEmptyDimensionIsBounded() {
        // "cols 0": no values, but Eigen loops over the columns of a 0 x N matrix; this
        // header used to hang (found by fuzz_dmat). A dimension larger than the file is refused.
        QVERIFY_THROWS_EXCEPTION(InputError, parseDmat("12099999090 0\n", "a.dmat"));
        QVERIFY_THROWS_EXCEPTION(InputError, parseDmat("0 0\n0 12099999090\n", "b.dmat"));
        QCOMPARE(parseDmat("3 0\n", "c.dmat").cols(), Eigen::Index(3));
        QCOMPARE(parseDmat("0 0\n", "d.dmat").size(), Eigen::Index(0));
    }

    void missingFileIsIoError() {
        QVERIFY_THROWS_EXCEPTION(IoError, readSegmentation("/nonexistent/x.seg"));
    }

    void shapeSaveLoadRoundTrip() {
        QTemporaryDir dir;
        const Shape cube = zmtest::annotatedCube();
        const std::string mesh = saveShape(cube, dir.path().toStdString(), "cube", "ply");
        const LoadedShape loaded = loadShape(mesh);
        QCOMPARE(loaded.shape.faceSegments, cube.faceSegments);
        QCOMPARE(loaded.shape.mesh.faceCount(), 12);
        QVERIFY(loaded.validation.topology.watertight());
        QVERIFY(std::abs(loaded.shape.mesh.signedVolume() - 1.0) < 1e-12);
        QVERIFY(loaded.shape.faceLabel(4) == (VdrLabel{VdrLabel::Zone::Restricted, 0.1}));
        QCOMPARE(loaded.shape.faceLabel(2).alpha(), -1);  // seat: restricted, infinite
        QVERIFY(loaded.shape.faceLabel(2).infinite());
        QVERIFY(loaded.shape.faceSalient(3));
        QVERIFY(loaded.warnings.empty());
    }

    void animalWithSkeletonRoundTrip() {
        QTemporaryDir dir;
        Shape s = zmtest::annotatedCube();
        s.annotations.role = ShapeRole::Animal;
        LbsDeformerSpec lbs;
        lbs.skeleton.joints = {Vec3(0.5, 0.1, 0.5), Vec3(0.5, 0.9, 0.5)};
        lbs.skeleton.bones = {{0, 1}};
        lbs.skeleton.jointNames = {"hip", "head"};
        lbs.weights = Eigen::MatrixXd::Ones(8, 1);
        s.annotations.lbs = lbs;
        const std::string mesh = saveShape(s, dir.path().toStdString(), "blob", "obj");
        QVERIFY(QFile::exists(dir.path() + "/blob.tgf"));
        QVERIFY(QFile::exists(dir.path() + "/blob-weights.dmat"));
        const LoadedShape loaded = loadShape(mesh);
        QVERIFY(loaded.shape.annotations.lbs.has_value());
        QCOMPARE(loaded.shape.annotations.lbs->skeleton.jointNames[1], std::string("head"));
        QCOMPARE(loaded.shape.annotations.lbs->weights.rows(), 8);
    }

    void segmentationCountMismatchNamesBothFiles() {
        QTemporaryDir dir;
        const Shape cube = zmtest::annotatedCube();
        const std::string mesh = saveShape(cube, dir.path().toStdString(), "cube", "off");
        const std::string seg = (dir.path() + "/cube.seg").toStdString();
        writeText(seg, "0\n0\n1\n");
        try {
            loadShape(mesh);
            QFAIL("accepted a mismatched segmentation");
        } catch (const InputError& e) {
            const QString what = e.what();
            QVERIFY2(what.startsWith(QString::fromStdString(seg)), qPrintable(what));
            QVERIFY2(what.contains("has 3 segment ids but the mesh cube.off has 12 faces"), qPrintable(what));
        }
    }

    void weightsRowMismatchIsError() {
        QTemporaryDir dir;
        Shape s = zmtest::annotatedCube();
        s.annotations.role = ShapeRole::Animal;
        LbsDeformerSpec lbs;
        lbs.skeleton.joints = {Vec3(0, 0, 0), Vec3(0, 1, 0)};
        lbs.skeleton.bones = {{0, 1}};
        lbs.weights = Eigen::MatrixXd::Ones(5, 1);
        s.annotations.lbs = lbs;
        const std::string mesh = saveShape(s, dir.path().toStdString(), "bad", "ply");
        try {
            loadShape(mesh);
            QFAIL("accepted weights with the wrong row count");
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains("skinning weights have 5 rows but the mesh has 8 vertices"), e.what());
        }
    }

    void reorientZUpToYUp() {
        Shape s = zmtest::annotatedCube();
        // Stretch the cube along z so we can see where that axis goes.
        for (Vec3& v : s.mesh.vertices) v.z() *= 3;
        const double volume = s.mesh.signedVolume();
        makeUpright(s, UpAxis::parse("+z"));
        const auto box = s.mesh.bounds();
        QVERIFY(std::abs(box.sizes().y() - 3) < 1e-12);  // the long z side now points up
        QVERIFY(std::abs(box.sizes().z() - 1) < 1e-12);
        QVERIFY(std::abs(s.mesh.signedVolume() - volume) < 1e-9);  // still outward
        QCOMPARE(s.annotations.up.toString(), std::string("+y"));
    }

    void rotationParsing() {
        const Eigen::Matrix3d r = parseRotation("x:90");
        QVERIFY((r * Vec3(0, 1, 0) - Vec3(0, 0, 1)).norm() < 1e-12);
        QVERIFY((parseRotation("-y>+y") * Vec3(0, -1, 0) - Vec3(0, 1, 0)).norm() < 1e-12);
        QVERIFY_THROWS_EXCEPTION(UsageError, parseRotation("q:90"));
        QVERIFY_THROWS_EXCEPTION(UsageError, parseRotation("x:ninety"));
    }
};

QTEST_APPLESS_MAIN(TestShapeFormats)
#include "test_shape_formats.moc"
