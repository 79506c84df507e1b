#pragma once
// The studio's design request and result in the engine's terms: a DesignJob runs the
// engine's DesignRun (run/DesignRun.h) — the same pipeline and defaults as `zoomorph design`
// — and turns its outcome into the document's DesignResult. No pipeline step is here.
#include "document/DesignJob.h"

#include "run/DesignRun.h"

#include <memory>

namespace zm::doc {

/// The engine request of a studio request: a new design, or (with `session`) "Refine from
/// this" (a search node), "Refine from this pose" or base-shape control ("Merge this shape").
/// Throws UsageError for a search node the session does not have.
zm::DesignRequest engineRequest(const DesignJobRequest& request);
/// The document's result of a finished run, with the engine's report as JSON (reportJson).
std::shared_ptr<DesignResult> designResultFrom(const zm::DesignOutcome& outcome, const DesignJobRequest& request);
/// The engine report a result carries (reportJson). Throws InputError when it has none.
zm::DesignReport designReport(const DesignResult& result);
/// One line per base removal of the report: the user's, each automatic decision with its
/// reasons, and each loose fragment dropped after the merge.
QStringList removalLines(const zm::DesignReport& report);

}  // namespace zm::doc
