// The plugin host with good and deliberately broken plugins: the host must refuse or
// disable each broken one with a clear message and keep the others working.
#include "core/Error.h"
#include "pluginhost/PluginHost.h"

#include <zoomorph/sdk/Version.h>

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace zm;

namespace {

/// An evaluation context whose quantities are never needed by the test terms.
class NullContext final : public sdk::EvaluationContext {
public:
    sdk::MeshView animalRest() override { return {}; }
    sdk::MeshView animalDeformed() override { return {}; }
    sdk::ArrayView<Eigen::Vector3d> animalVertexNormals() override { return {}; }
    sdk::Adjacency animalVertexNeighbours() override { return {}; }
    sdk::ArrayView<std::uint8_t> animalFaceSalient() override { return {}; }
    sdk::ArrayView<Eigen::Vector3d> animalRestHandles() override { return {}; }
    sdk::ArrayView<Eigen::Vector3d> animalHandles() override { return {}; }
    bool animalDeformationValid() override { return true; }
    double animalGeodesicDiameter() override { return 1; }
    double deformationNormalizer() override { return 1; }
    sdk::MeshView baseRest() override { return {}; }
    sdk::MeshView baseDeformed() override { return {}; }
    sdk::ArrayView<Eigen::Vector3d> baseSegmentScales() override { return {}; }
    sdk::ArrayView<std::int8_t> animalVertexZones() override { return {}; }
    sdk::ArrayView<std::uint8_t> animalVertexInsideBase() override { return {}; }
    sdk::ArrayView<double> animalDistanceToBase() override { return {}; }
    sdk::ArrayView<Eigen::Vector3d> animalDistanceGradient() override { return {}; }
    sdk::ArrayView<int> registrationSamples() override { return {}; }
    double sceneDiagonal() override { return 1; }
    Eigen::Vector3d up() override { return Eigen::Vector3d::UnitY(); }
    const sdk::SalientVisibility& salientVisibility() override { return visibility_; }

private:
    sdk::SalientVisibility visibility_;
};

const PluginRecord* find(const PluginHost& host, const std::string& idOrFile) {
    for (const auto& r : host.plugins())
        if (r.manifest.id == idOrFile || r.manifest.path.find(idOrFile) != std::string::npos) return &r;
    return nullptr;
}

}  // namespace

class TestPluginHost : public QObject {
    Q_OBJECT
    PluginHost host_;

private slots:
    void initTestCase() { host_.loadFrom({ZM_TEST_PLUGIN_DIR, "/nonexistent/folder"}); }

    // A plugin installed by zoomorph_add_plugin under the application's prefix is found.
    void searchPathsCoverTheInstallLayout() {
        qputenv("ZOOMORPH_PLUGIN_PATH", "/a:/b");
        const std::vector<std::string> p = PluginHost::defaultSearchPaths("/opt/zoomorph/bin");
        qunsetenv("ZOOMORPH_PLUGIN_PATH");
        for (const char* expected : {"/opt/zoomorph/bin/plugins", "/opt/zoomorph/lib/zoomorph/plugins",
                                     "/opt/zoomorph/share/zoomorph/plugins", "/a", "/b"})
            QVERIFY2(std::find(p.begin(), p.end(), std::string(expected)) != p.end(), expected);
    }

    void goodPluginLoads() {
        const PluginRecord* r = find(host_, "test.good");
        QVERIFY(r);
        QVERIFY2(r->status == PluginRecord::Status::Loaded, r->message.c_str());
        QCOMPARE(r->manifest.version, std::string("1.2.3"));
        QCOMPARE(r->energyTerms, (std::vector<std::string>{"constant", "nan-after-two"}));
        auto term = host_.createEnergyTerm("constant");
        QCOMPARE(term->parameters().at(0).name, std::string("value"));
        NullContext ctx;
        sdk::ParameterValues v;
        v.set("value", 4.0);
        QCOMPARE(term->evaluate(ctx, v).value(), 4.0);
    }

    void incompatibleManifestIsRefusedBeforeLoading() {
        const PluginRecord* r = find(host_, "test.future");
        QVERIFY(r);
        QVERIFY2(r->status == PluginRecord::Status::Refused, r->message.c_str());
        // The library does not exist: refusing it proves the manifest was checked first.
        QVERIFY2(QString::fromStdString(r->message).contains(QStringLiteral("needs SDK 7.0 to 7.9, this Zoomorph has SDK " ZOOMORPH_SDK_VERSION_STRING)),
                 r->message.c_str());
    }

    void libraryBuiltForAnotherSdkIsRefused() {
        const PluginRecord* r = find(host_, "test.oldsdk");
        QVERIFY(r);
        QVERIFY2(r->status == PluginRecord::Status::Refused, r->message.c_str());
        QVERIFY2(QString::fromStdString(r->message).contains(QStringLiteral("refused SDK " ZOOMORPH_SDK_VERSION_STRING)), r->message.c_str());
    }

    void missingLibraryAndBrokenManifest() {
        const PluginRecord* missing = find(host_, "test.missing");
        QVERIFY(missing);
        QVERIFY2(missing->status == PluginRecord::Status::Failed, missing->message.c_str());
        QVERIFY(QString::fromStdString(missing->message).contains("cannot load library"));
        const PluginRecord* broken = find(host_, "broken.zmplugin.json");
        QVERIFY(broken);
        QVERIFY2(broken->status == PluginRecord::Status::Refused, broken->message.c_str());
        QVERIFY2(QString::fromStdString(broken->message).contains("invalid JSON in plugin manifest"), broken->message.c_str());
    }

    void manifestThatLiesIsRefused() {
        const PluginRecord* r = find(host_, "test.liar");
        QVERIFY(r);
        QVERIFY(r->status != PluginRecord::Status::Loaded);
        QVERIFY2(QString::fromStdString(r->message).contains("something-else"), r->message.c_str());
    }

    void throwingTermDisablesItsPluginOnly() {
        auto thrower = host_.createEnergyTerm("thrower");
        NullContext ctx;
        QVERIFY(!thrower->evaluate(ctx, {}).has_value());
        QVERIFY(thrower->disabled());
        const PluginRecord* r = find(host_, "test.throwing");
        QVERIFY2(r->status == PluginRecord::Status::Disabled, r->message.c_str());
        QVERIFY2(QString::fromStdString(r->message).contains("deliberate failure in evaluate"), r->message.c_str());
        // The other plugin still works.
        auto constant = host_.createEnergyTerm("constant");
        // No value given: the host fills the declared default (2.5) before calling.
        QCOMPARE(constant->evaluate(ctx, {}).value(), 2.5);
    }

    void nanResultDisablesPlugin() {
        PluginHost host;
        host.loadFrom({ZM_TEST_PLUGIN_DIR});
        auto term = host.createEnergyTerm("nan-after-two");
        NullContext ctx;
        QCOMPARE(term->evaluate(ctx, {}).value(), 1.0);
        QCOMPARE(term->evaluate(ctx, {}).value(), 1.0);
        QVERIFY(!term->evaluate(ctx, {}).has_value());
        QVERIFY(QString::fromStdString(find(host, "test.good")->message).contains("returned NaN"));
        QVERIFY_THROWS_EXCEPTION(UsageError, host.createEnergyTerm("constant"));  // whole plugin disabled
    }

    void unknownTermNamesTheAvailableOnes() {
        try {
            host_.createEnergyTerm("no-such-term");
            QFAIL("created an unknown term");
        } catch (const UsageError& e) {
            QVERIFY2(QString(e.what()).contains("no energy term 'no-such-term' (available: constant"), e.what());
        }
    }

    // SDK 1.1: a manifest describes its terms; the host lists them in order, the default-on
    // ones make the default term list.
    void manifestDescribesTheTerms() {
        const EnergyTermInfo* constant = host_.energyTerm("constant");
        QVERIFY(constant);
        QCOMPARE(constant->label, std::string("Constant term"));
        QCOMPARE(constant->description.equation, std::string("E_c"));
        QCOMPARE(constant->description.description, std::string("Returns its parameter."));
        QVERIFY(constant->description.defaultOn);
        QCOMPARE(constant->description.order, 5);
        QCOMPARE(constant->parameters.at(0).name, std::string("value"));
        QCOMPARE(constant->pluginId, std::string("test.good"));
        const EnergyTermInfo* undescribed = host_.energyTerm("nan-after-two");
        QVERIFY(undescribed);
        QCOMPARE(undescribed->label, std::string("NaN after two calls"));  // the term's own label()
        QVERIFY(!undescribed->description.defaultOn);
        QCOMPARE(undescribed->description.order, TermDescription::kDefaultOrder);
        QCOMPARE(host_.defaultEnergyTermIds(), std::vector<std::string>{"constant"});
        const std::vector<EnergyTermInfo> all = host_.energyTerms();
        QVERIFY(!all.empty());
        QCOMPARE(all.front().id, std::string("constant"));  // order 5 before the undescribed 1000s
    }

    void manifestTermDescriptionsAreValidated() {
        const std::string head = R"({"id": "t", "version": "1", "library": "libt.so", "sdk": {"min": "1.0", "max": "1.9"}, "provides": [)";
        auto parse = [&](const std::string& entry) { return parsePluginManifest(head + entry + "]}", "t.zmplugin.json"); };
        const PluginManifest good = parse(
            R"({"kind": "energy-term", "id": "a", "label": "A", "equation": "E_a", "description": "d", "default-on": true, "order": -3, "x-note": 1})");
        QCOMPARE(good.provides.at(0).term.label, std::string("A"));
        QCOMPARE(good.provides.at(0).term.order, -3);
        QVERIFY(good.provides.at(0).term.defaultOn);
        const std::pair<const char*, const char*> bad[] = {
            {R"({"kind": "energy-term", "id": "a", "order": "ten"})", "\"order\" must be an integer"},
            {R"({"kind": "energy-term", "id": "a", "order": 1.5})", "\"order\" must be an integer"},
            {R"({"kind": "energy-term", "id": "a", "order": 10000000})", "\"order\" must lie in"},
            {R"({"kind": "energy-term", "id": "a", "default-on": "yes"})", "\"default-on\" must be true or false"},
            {R"({"kind": "energy-term", "id": "a", "label": 3})", "\"label\" must be a string"},
            {R"({"kind": "energy-term", "id": "a", "colour": "red"})", "unknown key \"colour\""},
            {R"({"kind": "animal-deformer", "id": "d", "label": "D"})", "describes energy terms only"},
            {R"({"kind": "energy-term", "id": ""})", "\"id\" must not be empty"},
        };
        for (const auto& [entry, expected] : bad) {
            try {
                parse(entry);
                QFAIL(qPrintable(QStringLiteral("accepted %1").arg(entry)));
            } catch (const InputError& e) {
                QVERIFY2(QString(e.what()).contains(expected), e.what());
                QVERIFY2(QString(e.what()).startsWith("t.zmplugin.json: "), e.what());  // names the file
            }
        }
    }

    // SDK 1.1 traits and prepare() reach the host for a 1.1 plugin only; a 1.0 library (no
    // zoomorph_plugin_sdk_minor) keeps the 1.0 meaning and its vtable is not read beyond 1.0.
    void sdk11TraitsAndPrepareOnlyFor11Plugins() {
        QCOMPARE(find(host_, "test.good")->sdkMinor, ZOOMORPH_SDK_VERSION_MINOR);
        QVERIFY(host_.energyTerm("constant")->baseRegulariser);
        QVERIFY(!host_.energyTerm("constant")->normalisedBySearchDm);
        auto constant = host_.createEnergyTerm("constant");
        QVERIFY(constant->isBaseRegulariser());
        NullContext ctx;
        QVERIFY(constant->prepare(ctx, {}));
        QCOMPARE(constant->evaluate(ctx, {}).value(), 1002.5);  // prepared once

        const PluginRecord* old = find(host_, "test.v10");
        QVERIFY(old);
        QVERIFY2(old->status == PluginRecord::Status::Loaded, old->message.c_str());
        QCOMPARE(old->sdkMinor, 0);
        const EnergyTermInfo* info = host_.energyTerm("old-style");
        QVERIFY(info && !info->normalisedBySearchDm && !info->baseRegulariser);
        auto term = host_.createEnergyTerm("old-style");
        QVERIFY(!term->normalisedBySearchDm() && !term->isBaseRegulariser());
        QVERIFY(term->prepare(ctx, {}));  // not called: it would throw and disable the plugin
        QCOMPARE(term->evaluate(ctx, {}).value(), 1.0);
        QVERIFY(old->status == PluginRecord::Status::Loaded);
    }

    // A deformer plugin built against 1.2 loads into the 1.3 host, binds to a rig that carries
    // the 1.3 members, deforms, and is never asked for the 1.3 handleEdges() (its vtable has
    // no such entry: the test plugin's override throws if it were called).
    void sdk12DeformerLoadsAndIsNotAskedFor13Functions() {
        const PluginRecord* old = find(host_, "test.v12-deformer");
        QVERIFY(old);
        QVERIFY2(old->status == PluginRecord::Status::Loaded, old->message.c_str());
        QCOMPARE(old->sdkMinor, 2);
        auto deformer = host_.createDeformer("old-spine");
        const std::vector<Eigen::Vector3d> vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
        sdk::AnimalRig rig;
        rig.restMesh.vertices = {vertices.data(), vertices.size()};
        rig.deformerBlock = R"({"type":"old-spine"})";
        rig.placementScale = 2;
        deformer->bind(rig, {});
        QCOMPARE(deformer->restHandles().size(), std::size_t(2));
        QVERIFY(deformer->handleEdges().empty());
        const std::vector<Eigen::Vector3d> handles = {{0, 0, 1}, {1, 1, 0}};
        std::vector<Eigen::Vector3d> out;
        deformer->deform({handles.data(), handles.size()}, out);
        QCOMPARE(out.at(2), Eigen::Vector3d(1, 1, 1));
        QVERIFY(old->status == PluginRecord::Status::Loaded);
    }
};

QTEST_APPLESS_MAIN(TestPluginHost)
#include "test_plugin_host.moc"
