#include "document/BatchPairResult.h"

#include "document/DesignRunAdapter.h"

#include "core/Error.h"
#include "io/AtomicFile.h"
#include "io/MeshIO.h"
#include "run/DesignReportJson.h"

#include <nlohmann/json.hpp>

namespace zm::doc {

std::shared_ptr<DesignResult> designResultFromFiles(const std::string& meshPath, const std::string& reportPath,
                                                    const QString& baseId, const QString& animalId) {
    nlohmann::ordered_json j;
    try {
        j = nlohmann::ordered_json::parse(readFileToString(reportPath));
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(reportPath, std::string("the design report is not JSON: ") + e.what());
    }
    zm::DesignOutcome outcome;
    outcome.report = designReportFromJson(j, reportPath);
    outcome.mesh = readMesh(meshPath);
    outcome.configuration = outcome.report.animals.at(0).refined;
    DesignJobRequest request;
    request.baseId = baseId;
    request.animalId = animalId;
    request.seed = outcome.report.seed;
    return designResultFrom(outcome, request);
}

}  // namespace zm::doc
