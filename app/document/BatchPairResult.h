#pragma once
// A pair that `zoomorph batch` designed (docs/batch.md) as the document's design result:
// its result mesh and the design report `zoomorph design` wrote beside it, so that the
// studio opens the pair as a project with its result (File ▸ Open Batch, double-click)
// without designing it again.
#include "document/DesignResult.h"

#include <QString>

#include <memory>
#include <string>

namespace zm::doc {

/// The result of the project's base `baseId` and animal `animalId` from the pair's files.
/// Throws IoError / InputError naming the file that is missing or malformed.
std::shared_ptr<DesignResult> designResultFromFiles(const std::string& meshPath, const std::string& reportPath,
                                                    const QString& baseId, const QString& animalId);

}  // namespace zm::doc
