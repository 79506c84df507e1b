#include "DesignSupport.h"

#include "PluginSupport.h"
#include "ShapeArgument.h"
#include "TermList.h"

#include "core/Error.h"
#include "energy/AnimalDeformerBinding.h"
#include "io/AtomicFile.h"
#include "run/DesignRun.h"
#include "run/SearchSummary.h"

#include <cstdlib>
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>

#include <unistd.h>  // write, alarm, _exit (async-signal-safe)

namespace zm::cli {

std::atomic<bool> gInterrupted{false};

namespace {
// Ctrl-C (docs/reliability.md, "Cancel"): the steps that poll gInterrupted stop well
// within a second and the command ends with "cancelled; nothing was written". A step that
// does not poll (problem preparation, the full-resolution deformation, a CGAL call) is
// ended by the alarm one second later with the same message — or, once the outputs are
// being written, a message saying so: every output is written atomically (a temporary
// file renamed into place), so each is complete or absent. A second Ctrl-C ends at once.
// Only async-signal-safe calls in the handlers: write, alarm, _exit.
char gCommandLine[64] = "zoomorph";
std::atomic<bool> gWritingOutputs{false};

void say(const char* text) {
    std::size_t n = 0;
    while (text[n]) ++n;
    (void)!::write(STDERR_FILENO, text, n);
}

void endNow(int) {
    say(gCommandLine);
    say(gWritingOutputs ? ": cancelled while writing; each output file is complete or absent\n"
                        : ": cancelled; nothing was written\n");
    ::_exit(130);
}

void onInterrupt(int) {
    if (gInterrupted.exchange(true)) endNow(0);
    ::alarm(1);
}

}  // namespace

void installInterruptHandler(const char* command) {
    std::snprintf(gCommandLine, sizeof gCommandLine, "zoomorph %s", command);
    std::signal(SIGALRM, endNow);
    std::signal(SIGINT, onInterrupt);
}

void markWritingOutputs() {
    if (gInterrupted) throw CancelledError();
    gWritingOutputs = true;
}

void declareDesignOptions(ArgParser& p) {
    p.option("base").option("animal", true).option("weights").option("seed").option("threads").option("generations")
        .option("proxy-faces").option("plugin-path", true).option("base-seg").option("animal-seg").option("base-annotations").option("animal-annotations").option("refine-step").option("refine-step-per-bone")
        .option("search-nodes").option("search-seconds").option("search-depth").option("search-branching").option("search-descents").flag("placements-compete").option("limb-alignment").option("pose").option("terms")
        .option("param", true)
        .option("correspondence").option("animal-scale-range");
}

OptimizerOptions optimizerOptionsFrom(const ArgParser& p, const PluginHost& host) {
    OptimizerOptions o;
    o.seed = static_cast<std::uint64_t>(p.number("seed", 1, 0, 1e18));
    o.maxGenerations = static_cast<int>(p.number("generations", 150, 0, 100000));
    o.threads = static_cast<int>(p.number("threads", 2, 1, 64));
    o.initialStep = p.number("refine-step", o.initialStep, 1e-6, 1.0);
    o.stepPerBoneLength = p.number("refine-step-per-bone", o.stepPerBoneLength, 0, 10);
    o.searchNodeBudget = static_cast<int>(p.number("search-nodes", o.searchNodeBudget, 1, 1e6));
    o.searchSeconds = p.number("search-seconds", o.searchSeconds, 0, 1e6);
    o.searchMaxDepth = static_cast<int>(p.number("search-depth", o.searchMaxDepth, 1, 64));
    o.searchBranching = static_cast<int>(p.number("search-branching", o.searchBranching, 0, 1e6));
    o.searchDescents = static_cast<int>(p.number("search-descents", o.searchDescents, 0, 4096));
    o.placementsCompete = p.has("placements-compete");
    if (p.has("limb-alignment")) {
        const std::string v = p.value("limb-alignment");
        if (v == "off") o.limbAlignment = OptimizerOptions::LimbAlignment::Off;
        else if (v == "on") o.limbAlignment = OptimizerOptions::LimbAlignment::On;
        else if (v == "best") o.limbAlignment = OptimizerOptions::LimbAlignment::Best;
        else throw UsageError("", "--limb-alignment expects off, on or best (got \"" + v + "\")");
    }
    if (p.has("animal-scale-range")) {
        // MIN,MAX of σ: the animal's scale relative to its placement (its diagonal equal to the base's).
        const std::string v = p.value("animal-scale-range");
        const std::size_t comma = v.find(',');
        char* end = nullptr;
        const double lo = comma == std::string::npos ? 0 : std::strtod(v.c_str(), &end);
        const bool loOk = comma != std::string::npos && end == v.c_str() + comma;
        const double hi = loOk ? std::strtod(v.c_str() + comma + 1, &end) : 0;
        if (!loOk || *end != '\0' || !(lo >= 0.05) || !(hi <= 20) || !(lo <= hi))
            throw UsageError("", "--animal-scale-range expects MIN,MAX with 0.05 <= MIN <= MAX <= 20 (got \"" + v + "\")");
        o.minAnimalScale = lo;
        o.maxAnimalScale = hi;
    }
    if (p.has("weights")) o.weights = parseWeights(p.value("weights"));
    o.terms = termsOption(p, host);  // the defaults, in their order, without --terms
    o.termParameters = paramOptions(p, host, o.terms);
    return o;
}

DesignSetup prepareDesign(const ArgParser& p, bool allowSeveralAnimals) {
    if (!p.has("base") || !p.has("animal")) throw UsageError("", "--base SHAPE and --animal SHAPE are required");
    if (p.values("animal").size() > 1 && !allowSeveralAnimals)
        throw UsageError("", "this command takes one --animal (zoomorph design accepts several)");
    DesignSetup s;
    s.request.proxyFaces = static_cast<int>(p.number("proxy-faces", DesignDefaults::kProxyFaces, 0, 1e7));
    s.host = std::make_unique<PluginHost>();
    loadPlugins(*s.host, p.values("plugin-path"));
    s.request.optimizer = optimizerOptionsFrom(p, *s.host);  // usage errors before the shapes are loaded
    // --base-annotations / --animal-annotations: a NAME.shape.json from elsewhere (zoomorph
    // batch passes the annotation it made for a shape labelled by manifest.csv only).
    s.base = resolveShapeArgument(p.value("base"), {p.value("base-seg"), p.value("base-annotations")});
    s.animal = resolveShapeArgument(p.values("animal")[0], {p.value("animal-seg"), p.value("animal-annotations")});
    for (std::size_t k = 1; k < p.values("animal").size(); ++k) s.moreAnimals.push_back(resolveShapeArgument(p.values("animal")[k]));
    s.request.base = s.base.shape;
    s.request.baseId = s.base.meshPath;
    auto fileOf = [](const LoadedShape& a) { return a.annotationsPath.empty() ? a.meshPath : a.annotationsPath; };
    s.request.animals.push_back({s.animal.shape, s.animal.meshPath, {}, fileOf(s.animal)});
    for (const LoadedShape& a : s.moreAnimals) s.request.animals.push_back({a.shape, a.meshPath, {}, fileOf(a)});
    // An animal whose deformer no loaded plugin provides: named by its annotations file.
    auto checkDeformer = [&](const LoadedShape& a) {
        if (a.shape.annotations.role != ShapeRole::Animal) return;  // DesignProblem says what is wrong
        requireDeformer(*s.host, a.shape.annotations, a.annotationsPath.empty() ? a.meshPath : a.annotationsPath);
    };
    checkDeformer(s.animal);
    for (const LoadedShape& a : s.moreAnimals) checkDeformer(a);
    std::cerr << "[prepare] " << s.base.shape.name << " + " << s.animal.shape.name << "\n";
    s.problem = prepareDesignProblem(s.request);
    return s;
}

void printOptimizerProgress(const OptimizerProgress& pr) {
    if (pr.stage == "refine")
        std::cerr << "\r[refine] generation " << pr.step << "/" << pr.steps << "  E = " << pr.bestEnergy << "   " << std::flush;
    else
        std::cerr << "\r[search] " << pr.step << "/" << pr.steps << " nodes  E = " << pr.bestEnergy << "   " << std::flush;
}

nlohmann::ordered_json correspondenceJson(const std::vector<std::pair<int, int>>& pairs, const DesignProblem& problem) {
    return segmentPairsJson(namedPairs(problem, pairs));
}

void writeJsonFile(const std::string& path, const nlohmann::ordered_json& j) {
    const std::string text = j.dump(2) + "\n";
    writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

namespace {

int segmentNamed(const Shape& s, const std::string& name, const std::string& role) {
    for (const auto& [id, info] : s.annotations.segments)
        if (info.name == name) return id;
    std::string known;
    for (const auto& [id, info] : s.annotations.segments) known += (known.empty() ? "" : ", ") + info.name;
    throw UsageError("", "option --correspondence: the " + role + " '" + s.name + "' has no segment '" + name + "' (it has " +
                             known + ")");
}

}  // namespace

std::vector<std::vector<std::pair<int, int>>> requestedCorrespondences(const ArgParser& p, const DesignProblem& problem) {
    if (!p.has("correspondence")) return {};
    std::vector<std::pair<int, int>> pairs;
    const std::string text = p.value("correspondence");
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find(',', start), text.size());
        const std::string item = text.substr(start, end - start);
        const std::size_t eq = item.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
            throw UsageError("", "option --correspondence: '" + item + "' is not ANIMAL_SEGMENT=BASE_SEGMENT");
        pairs.push_back({segmentNamed(problem.animal(), item.substr(0, eq), "animal"),
                         segmentNamed(problem.base(), item.substr(eq + 1), "base")});
        start = end + 1;
    }
    return {pairs};
}

std::map<int, Vec3> posePins(const ArgParser& p, const DesignProblem& problem, PluginHost& host) {
    std::map<int, Vec3> pins;
    if (!p.has("pose")) return pins;
    const Configuration pose = readConfigurationFor(p.value("pose"), problem, host);
    if (pose.pinnedHandles.empty())
        throw UsageError("", "option --pose: " + p.value("pose") + " pins no handles (list them in \"pinnedHandles\")");
    for (int h : pose.pinnedHandles) pins[h] = pose.animalHandles[h];
    return pins;
}

Configuration readConfigurationFor(const std::string& path, const DesignProblem& problem, PluginHost& host) {
    Configuration c = readConfiguration(path);
    const std::size_t handles = bindAnimalDeformer(problem, host)->restHandles().size();  // the deformer's count
    if (c.animalHandles.size() != handles)
        throw InputError(path, "has " + std::to_string(c.animalHandles.size()) + " animal handles; the " + problem.deformerId() +
                                   " deformer of '" + problem.animal().name + "' has " + std::to_string(handles));
    if (static_cast<int>(c.baseScales.size()) != problem.baseModel().parameterCount())
        throw InputError(path, "has " + std::to_string(c.baseScales.size()) + " base scales; the base '" + problem.base().name +
                                   "' has " + std::to_string(problem.baseModel().parameterCount()));
    for (int h : c.pinnedHandles)
        if (h < 0 || h >= static_cast<int>(handles)) throw InputError(path, "pins handle " + std::to_string(h) + ", which does not exist");
    const auto animalIds = problem.animal().segmentIds(), baseIds = problem.base().segmentIds();
    for (const auto& [sa, sb] : c.correspondence)
        if (std::find(animalIds.begin(), animalIds.end(), sa) == animalIds.end() ||
            std::find(baseIds.begin(), baseIds.end(), sb) == baseIds.end())
            throw InputError(path, "the correspondence pairs segments " + std::to_string(sa) + " and " + std::to_string(sb) +
                                       ", which the shapes do not have");
    return c;
}

}  // namespace zm::cli
