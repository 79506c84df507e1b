#include "document/DesignSession.h"

#include "document/EnergyJob.h"
#include "energy/DesignProblem.h"
#include "optimize/BaseShapeControl.h"

#include <QCoreApplication>
#include <QStringList>

#include <chrono>

namespace zm::doc {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("zm::doc::DesignSession", text); }

QString segmentName(const Shape& shape, int id) {
    const auto it = shape.annotations.segments.find(id);
    if (it != shape.annotations.segments.end() && !it->second.name.empty()) return QString::fromStdString(it->second.name);
    return QString::number(id);
}
}  // namespace

DesignSession::DesignSession() = default;
DesignSession::~DesignSession() {
    if (!evaluator_ || !plugins) return;
    // Destroyed under the plugin mutex (now, or by the job that holds it). The problem
    // goes along: the evaluator and the control refer to it.
    struct Retired {
        std::shared_ptr<const DesignProblem> problem;
        std::unique_ptr<EnergyEvaluator> evaluator;
        std::unique_ptr<BaseShapeControl> control;
        ~Retired() { control.reset(), evaluator.reset(); }
    };
    auto r = std::make_shared<Retired>();
    r->problem = problem;
    r->evaluator = std::move(evaluator_);
    r->control = std::move(control_);
    plugins->retire(std::move(r));
}

int DesignSession::selectedNode(const EnergyWeights& w) const {
    if (!search) return -1;
    return selectBestNode(*search, w);
}

QString DesignSession::correspondenceText(int node) const {
    if (!search || !problem || node < 0 || node >= static_cast<int>(search->nodes.size())) return {};
    const CorrespondenceNode& n = search->nodes[node];
    if (n.pairs.empty())
        return n.placement ? tr("rigid placement (no segment pairs)") : tr("no segment pairs, turn %1×90°").arg(n.turn);
    return pairsText(*problem, n.pairs);
}

QString DesignSession::pairsText(const DesignProblem& problem, const std::vector<std::pair<int, int>>& pairs) {
    if (pairs.empty()) return tr("rigid placement (no segment pairs)");
    QStringList parts;
    for (const auto& [a, b] : pairs)
        parts << QStringLiteral("%1→%2").arg(segmentName(problem.animal(), a), segmentName(problem.base(), b));
    return parts.join(QStringLiteral(", "));
}

DesignSession::ControlOutcome DesignSession::control(PluginHost& host, double baseWeight, const EnergyWeights& weights) {
    const auto t0 = std::chrono::steady_clock::now();
    if (!evaluator_) {
        evaluator_ = std::make_unique<EnergyEvaluator>(*problem, host, terms, termParameters);
        const double dm = configuration.deformationNormalizer > 0 ? configuration.deformationNormalizer
                                                                  : (search ? search->deformationNormalizer : 0);
        if (dm > 0) evaluator_->setDeformationNormalizer(dm);
        control_ = std::make_unique<BaseShapeControl>(*problem, *evaluator_, configuration);
    }
    ControlOutcome out;
    const BaseControlUpdate u = control_->update(baseWeight, weights);
    out.phi = u.phi;
    out.iterations = u.iterations;
    // Evaluate the final configuration once more so the deformed proxies are its own.
    out.energy = evaluator_->evaluateDeformationOnly(u.phi, weights);
    const TriangleMesh& baseMesh = problem->baseProxy().mesh;
    const TriangleMesh& animalMesh = problem->animalProxy().mesh;
    const std::vector<Vec3>& b = evaluator_->deformedBase();
    const std::vector<Vec3>& a = evaluator_->deformedAnimal();
    out.preview.vertices = b.size() == baseMesh.vertices.size() ? b : baseMesh.vertices;
    out.preview.faces = baseMesh.faces;
    const int offset = static_cast<int>(out.preview.vertices.size());
    const std::vector<Vec3>& av = a.size() == animalMesh.vertices.size() ? a : animalMesh.vertices;
    out.preview.vertices.insert(out.preview.vertices.end(), av.begin(), av.end());
    for (Tri f : animalMesh.faces) {
        for (int k = 0; k < 3; ++k) f[k] += offset;
        out.preview.faces.push_back(f);
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

}  // namespace zm::doc
