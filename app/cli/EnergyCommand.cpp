// `zoomorph energy --base SHAPE --animal SHAPE [--config PHI.json] [--weights T=W,...]
//                  [--terms a,b | +c,-d] [--param TERM.NAME=VALUE ...] [--proxy-faces N] [--json]`
// Prints every term of the configuration energy (Eq. 2) for a configuration (default: the
// animal at rest, placed on the base, undeformed).
#include "ArgParser.h"
#include "Commands.h"
#include "PluginSupport.h"
#include "ShapeArgument.h"
#include "TermList.h"

#include "core/Error.h"
#include "energy/EnergyEvaluator.h"
#include "run/DesignRequest.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace zm::cli {

int runEnergy(const Args& args) {
    ArgParser p;
    p.option("base").option("animal").option("config").option("weights").option("terms").option("proxy-faces")
        .option("base-proxy-faces").option("animal-proxy-faces").option("base-seg").option("animal-seg").option("plugin-path", true).option("benchmark").option("param", true).flag("json");
    p.parse(args);
    if (!p.has("base") || !p.has("animal") || !p.positionals().empty())
        throw UsageError("", "usage: zoomorph energy --base SHAPE --animal SHAPE [--config PHI.json] [--weights TERM=W,...] [--terms LIST] [--param TERM.NAME=VALUE] [--json]");
    const LoadedShape base = resolveShapeArgument(p.value("base"), {p.value("base-seg"), ""});
    const LoadedShape animal = resolveShapeArgument(p.value("animal"), {p.value("animal-seg"), ""});
    ProblemOptions options;
    const int proxy = static_cast<int>(p.number("proxy-faces", DesignDefaults::kProxyFaces, 0, 1e7));
    options.baseProxyFaces = options.animalProxyFaces = proxy;
    // Each proxy on its own (0: full resolution), to see which one an energy figure depends on.
    options.baseProxyFaces = static_cast<int>(p.number("base-proxy-faces", proxy, 0, 1e7));
    options.animalProxyFaces = static_cast<int>(p.number("animal-proxy-faces", proxy, 0, 1e7));
    const EnergyWeights weights = p.has("weights") ? parseWeights(p.value("weights")) : EnergyWeights{};

    PluginHost host;
    loadPlugins(host, p.values("plugin-path"));
    const std::vector<std::string> terms = termsOption(p, host);
    const TermParameters parameters = paramOptions(p, host, terms);
    const auto start = std::chrono::steady_clock::now();
    DesignProblem problem(base.shape, animal.shape, options);
    EnergyEvaluator evaluator(problem, host, terms, parameters);
    Configuration phi = p.has("config") ? readConfiguration(p.value("config")) : evaluator.restConfiguration();
    // E_df^a divides by the D_m of the search that produced the configuration (Eq. 3), as
    // `refine` and `design --start` evaluate it; without one (the rest pose) it stays raw.
    if (phi.deformationNormalizer > 0) evaluator.setDeformationNormalizer(phi.deformationNormalizer);
    const EnergyBreakdown e = evaluator.evaluate(phi, weights);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    reportDisabledPlugins(host);
    if (p.has("benchmark")) {
        // Timing harness (docs/benchmarks.md): N full evaluations of slightly different
        // configurations on one thread, so no quantity can be reused between them.
        const int n = static_cast<int>(p.number("benchmark", 100, 1, 1e7));
        const double diagonal = problem.base().mesh.bounds().diagonal().norm();
        std::vector<Configuration> configs(n, phi);
        for (int i = 0; i < n; ++i)
            for (Vec3& h : configs[i].animalHandles) h.y() += 1e-4 * diagonal * (i % 7);
        const auto t0 = std::chrono::steady_clock::now();
        double sink = 0;
        for (const Configuration& c : configs) sink += evaluator.evaluate(c, weights).total;
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::cout << "benchmark: " << n << " evaluations in " << s << " s = " << n / s
                  << " evaluations/s on one thread (base proxy " << problem.baseProxy().mesh.faceCount()
                  << " faces, animal proxy " << problem.animalProxy().mesh.faceCount() << " faces; checksum " << sink
                  << ")\n";
        return kExitOk;
    }

    if (p.has("json")) {
        nlohmann::ordered_json j;
        j["base"] = base.meshPath;
        j["animal"] = animal.meshPath;
        j["total"] = e.valid() ? nlohmann::ordered_json(e.total) : nlohmann::ordered_json("inf");
        auto& list = j["terms"] = nlohmann::ordered_json::array();
        for (const TermValue& t : e.terms) {
            nlohmann::ordered_json tj{{"id", t.id}, {"label", t.label}, {"weight", t.weight}};
            tj["value"] = std::isfinite(t.value) ? nlohmann::ordered_json(t.value) : nlohmann::ordered_json("inf");
            if (t.disabled) tj["disabled"] = true;
            list.push_back(tj);
        }
        j["deformationNormalizer"] = evaluator.deformationNormalizer();
        j["baseAdjacencyGap"] = problem.baseAdjacencyGap(problem.baseModel().partTransforms(phi.baseScales));
        j["proxyFaces"] = {{"base", problem.baseProxy().mesh.faceCount()}, {"animal", problem.animalProxy().mesh.faceCount()}};
        j["milliseconds"] = ms;
        std::cout << j.dump(2) << "\n";
    } else {
        for (const TermValue& t : e.terms)
            std::cout << std::left << std::setw(34) << t.label << std::right << std::setw(14)
                      << (t.disabled ? std::string("disabled") : (std::ostringstream() << t.value).str()) << "   × "
                      << t.weight << "\n";
        std::cout << std::left << std::setw(34) << "total E(phi, w)" << std::right << std::setw(14) << e.total << "\n";
    }
    return kExitOk;
}

}  // namespace zm::cli
