// The configuration file (docs/formats.md, "configuration.json"): round trip and refusals.
// Every refusal is a one-line zm::InputError naming the file — the contract the fuzz
// target fuzz_configuration checks on random inputs.
#include "core/Error.h"
#include "core/Quoted.h"
#include "energy/Configuration.h"

#include <QtTest>

using namespace zm;

namespace {

/// The message of the InputError that parsing `text` throws, or "" when it parses.
QString refusal(const std::string& text) {
    try {
        parseConfigurationJson(text, "phi.json");
    } catch (const InputError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

}  // namespace

class TestConfigurationJson : public QObject {
    Q_OBJECT
private slots:
    void roundTrip() {
        Configuration c;
        c.baseName = "chair";
        c.animalName = "horse";
        c.deformer = "lbs";
        c.animalHandles = {Vec3(0.5, -1.25, 2.0), Vec3(0, 0, 0)};
        c.baseScales = {1.0, 1.1};
        c.correspondence = {{4, 2}, {0, 0}};
        c.pinnedHandles = {1};
        c.animalScale = 0.9;
        c.deformationNormalizer = 3.5;
        const Configuration back = parseConfigurationJson(configurationToJson(c), "phi.json");
        QCOMPARE(back.baseName, c.baseName);
        QCOMPARE(back.animalHandles.size(), std::size_t(2));
        QCOMPARE(back.animalHandles[0].y(), -1.25);
        QCOMPARE(back.baseScales, c.baseScales);
        QVERIFY(back.correspondence == c.correspondence);
        QCOMPARE(back.pinnedHandles, c.pinnedHandles);
        QCOMPARE(back.animalScale, 0.9);
        QCOMPARE(back.deformationNormalizer, 3.5);
    }

    // The fuzz finding of session 2 (seed 1): a key with a newline made a two-line message.
    void unknownKeyWithNewlineStaysOnOneLine() {
        const QString m = refusal(R"({"correspond\nce": []})");
        QVERIFY(!m.isEmpty());
        QVERIFY2(!m.contains('\n'), qPrintable(m));
        QVERIFY2(m.startsWith("phi.json: "), qPrintable(m));
        QVERIFY2(m.contains(R"(correspond\nce)") && m.contains("unknown key"), qPrintable(m));
    }

    // 2^32 used to wrap to handle 0 through get<int>(); it must be refused.
    void indicesOutOfRangeAreRefused() {
        QVERIFY(refusal(R"({"pinnedHandles": [4294967296]})").contains("pinnedHandles"));
        QVERIFY(refusal(R"({"pinnedHandles": [18446744073709551615]})").contains("pinnedHandles"));
        QVERIFY(refusal(R"({"pinnedHandles": [-1]})").contains("pinnedHandles"));
        QVERIFY(refusal(R"({"pinnedHandles": [1.5]})").contains("pinnedHandles"));
        QVERIFY(refusal(R"({"correspondence": [{"animal": 2147483648, "base": 0}]})").contains("correspondence[0]"));
        QVERIFY(refusal(R"({"version": -1})").contains("version"));
        QVERIFY(refusal(R"({"version": 99})").contains("version"));
        QCOMPARE(refusal(R"({"pinnedHandles": [2147483647]})"), QString());
    }

    void quoteEscapesControlCharacters() {
        // expected: "a\tb\x01\"c\\\r\n" with the escapes written out
        const std::string expected = std::string("\"a") + '\\' + "tb" + '\\' + "x01" + '\\' + "\"c" + '\\' + '\\' +
                                     '\\' + "r" + '\\' + "n\"";
        QCOMPARE(quote("a\tb\x01\"c\\\r\n"), expected);
    }
};

QTEST_APPLESS_MAIN(TestConfigurationJson)
#include "test_configuration_json.moc"
