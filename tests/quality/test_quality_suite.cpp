// The pieces of the design-quality suite that can be checked without running designs:
// the repository's suite.json and hand-written annotations of the real pairs (against the
// benchmark meshes when ../shared is there), clear errors for bad suite files, the
// thresholds of issue 14, and the contact sheet's layout.
#include "batch/BitmapFont.h"
#include "batch/ContactSheet.h"
#include "suite/RealShapes.h"
#include "suite/SuiteReport.h"

#include "shape/AnnotationsJson.h"
#include "shape/ShapeIO.h"

#include "TestData.h"

#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <set>

using namespace zm;
using namespace zm::suite;
namespace fs = std::filesystem;

namespace {

const fs::path kPairs = ZM_QUALITY_PAIRS_DIR;

PairRow goodRow(double kept, double coincidence, double salient) {
    PairRow r;
    r.ok = r.closed = r.manifold = r.stands = true;
    r.pieces = 1;
    r.animalKept = kept;
    r.coincidence = coincidence;
    r.salientKept = salient;
    return r;
}

std::string errorOf(const std::string& json) {
    QTemporaryDir dir;
    const fs::path file = fs::path(dir.path().toStdString()) / "suite.json";
    std::ofstream(file) << json;
    try {
        readSuiteDefinition(file);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return {};
}

}  // namespace

class TestQualitySuite : public QObject {
    Q_OBJECT
private slots:
    void repositorySuiteListsTwelveRealPairs() {
        const SuiteDefinition d = readSuiteDefinition(kPairs / "suite.json");
        QVERIFY2(d.pairs.size() >= 12, qPrintable(QString::number(d.pairs.size())));
        std::set<std::string> categories;
        for (const auto& [name, s] : d.shapes) {
            const ShapeAnnotations a = readAnnotationsJson((kPairs / (name + ".shape.json")).string());
            QCOMPARE(QString::fromStdString(toString(a.role)), QString::fromStdString(s.role));
            categories.insert(a.category);
            bool salient = false, restricted = false;
            for (const auto& [id, info] : a.segments) {
                salient = salient || info.salient;
                restricted = restricted || (info.vdr.zone == VdrLabel::Zone::Restricted);
            }
            for (const auto& [f, o] : a.faceOverrides) {
                restricted = restricted || (o.vdr && o.vdr->zone == VdrLabel::Zone::Restricted);
                salient = salient || o.salient.value_or(false);
            }
            if (a.role == ShapeRole::Animal) QVERIFY2(salient, name.c_str());  // salient heads
            else QVERIFY2(restricted, name.c_str());  // a seat, a table top, an inside
        }
        for (const char* c : {"chair", "table", "cup", "vase", "fourleg", "octopus", "fish", "bird", "teddy"})
            QVERIFY2(categories.count(c), c);
    }

    void realShapesFitTheirBenchmarkMeshes() {
        ZM_REQUIRE_SHARED_DATA();
        const SuiteDefinition d = readSuiteDefinition(kPairs / "suite.json");
        for (const auto& [name, s] : d.shapes) {
            ShapeLoadOptions lo;
            lo.segPath = zmtest::sharedPath(QString::fromStdString(s.seg));
            lo.annotationsPath = (kPairs / (name + ".shape.json")).string();
            // Throws (naming the file) for overrides of missing faces or unknown segments.
            const LoadedShape loaded = loadShape(zmtest::sharedPath(QString::fromStdString(s.mesh)), lo);
            for (const std::string& w : loaded.warnings) QVERIFY2(w.find("no faces") == std::string::npos, (name + ": " + w).c_str());
            // Every segment of the mesh has a name: the labels were written for this annotator.
            for (int id : loaded.shape.segmentIds())
                QVERIFY2(loaded.shape.annotations.segments.count(id), (name + ": segment " + std::to_string(id)).c_str());
        }
    }

    void badSuiteFilesNameTheFileAndKey() {
        QVERIFY(errorOf("[1, 2]").find("suite.json") != std::string::npos);
        QVERIFY(errorOf("{\"format\": \"zoomorph-quality-suite\"}").find("shapes") != std::string::npos);
        const std::string shapes =
            "{\"format\": \"zoomorph-quality-suite\", \"shapes\": {\"c\": {\"mesh\": \"m.off\", \"seg\": \"m.seg\", "
            "\"role\": \"base\"}, \"h\": {\"mesh\": \"h.off\", \"seg\": \"h.seg\", \"role\": \"animal\"}}, ";
        QVERIFY(errorOf(shapes + "\"pairs\": [[\"c\", \"x\"]]}").find("pairs[0]: unknown shape \"x\"") != std::string::npos);
        QVERIFY(errorOf(shapes + "\"pairs\": [[\"h\", \"c\"]]}").find("is not a base") != std::string::npos);
        QVERIFY(errorOf(shapes + "\"pairs\": [[\"c\", \"h\"]]}").empty());
        const std::string typo = "{\"format\": \"zoomorph-quality-suite\", \"shapes\": {\"c\": {\"mesh\": \"m.off\", "
                                 "\"seg\": \"m.seg\", \"role\": \"base\", \"upp\": \"+z\"}}, \"pairs\": []}";
        QVERIFY(errorOf(typo).find("shapes.c: unknown key \"upp\"") != std::string::npos);
    }

    void thresholdsOfIssue14() {
        std::vector<PairRow> rows;
        for (int i = 0; i < 10; ++i) rows.push_back(goodRow(0.7, 0.3, 0.9));
        SuiteSummary s = summarise(rows);
        QVERIFY(s.allPass());
        rows[0].intrusion = 0.002;  // 0.2 % > 0.1 %
        s = summarise(rows);
        QVERIFY(!s.everyPairPasses && s.animalKeptPasses);
        QCOMPARE(s.passingPerPair, 9);
        rows[0].intrusion = 0;
        rows[1].salientKept = 0.4;  // 9 of 10 still >= 0.5: passes
        QVERIFY(summarise(rows).salientPasses);
        rows[2].salientKept = 0.4;  // 8 of 10: fails
        QVERIFY(!summarise(rows).salientPasses);
        rows[2].salientKept = std::numeric_limits<double>::quiet_NaN();  // no salient faces: not counted
        s = summarise(rows);
        QCOMPARE(s.salientPairs, 9);
        QCOMPARE(s.salientAtLeastHalf, 8);  // 8 < 0.9 x 9
        QVERIFY(!s.salientPasses);
        // A failed pair counts 0 in the medians: six failures out of ten pull the median down.
        for (int i = 4; i < 10; ++i) rows[i].ok = false;
        s = summarise(rows);
        QCOMPARE(s.failed, 6);
        QCOMPARE(s.medianAnimalKept, 0.0);
        QVERIFY(!s.animalKeptPasses && !s.everyPairPasses);
        QVERIFY(csvTable(rows).find("passesPerPair") != std::string::npos);
        QVERIFY(jsonReport(rows, s)["summary"]["allPass"] == false);
    }

    void contactSheetLaysOutLabelledTiles() {
        std::vector<SheetTile> tiles(3);
        tiles[0].title = "1 CHAIR+HORSE";
        tiles[0].picture = Image(40, 30, Rgba{10, 20, 30, 255});
        tiles[0].passes = true;
        tiles[1].title = "2 MUG+OCTOPUS";
        tiles[1].message = "EXIT 1: NO SKELETON";
        tiles[2].title = "3";
        tiles[2].picture = Image(40, 30, Rgba{10, 20, 30, 255});
        const Image sheet = composeContactSheet(tiles, "SUITE", 2, 40, 30);
        // Two columns, two rows; every cell is the tile, a 3-pixel frame and a 6-pixel gap,
        // the label lines 20 pixels each at scale 2, and one heading line on top.
        QCOMPARE(sheet.width(), 6 + 2 * (40 + 6 + 6));
        QCOMPARE(sheet.height(), 20 + 6 + 2 * (30 + 40 + 6 + 6));
        const int y0 = 20 + 6;
        QCOMPARE(sheet.pixel(6, y0), (Rgba{60, 160, 75, 255}));           // passing: green frame
        QCOMPARE(sheet.pixel(6 + 52, y0), (Rgba{205, 55, 45, 255}));      // failing: red frame
        QCOMPARE(sheet.pixel(6 + 3 + 5, y0 + 3 + 40 + 5), (Rgba{10, 20, 30, 255}));  // the picture
        QVERIFY(sheet.pixel(6 + 52 + 3 + 1, y0 + 3 + 40 + 1) == (Rgba{215, 215, 215, 255}));  // failed tile
        Image text(20, 20, Rgba{255, 255, 255, 255});
        QCOMPARE(drawText(text, 0, 0, "1+", Rgba{0, 0, 0, 255}), 2 * kGlyphAdvance);
        QCOMPARE(text.pixel(2, 0), (Rgba{0, 0, 0, 255}));      // top of the 1
        QCOMPARE(text.pixel(6 + 2, 3), (Rgba{0, 0, 0, 255}));  // centre of the +
        QCOMPARE(text.pixel(0, 0), (Rgba{255, 255, 255, 255}));
    }
};

QTEST_APPLESS_MAIN(TestQualitySuite)
#include "test_quality_suite.moc"
