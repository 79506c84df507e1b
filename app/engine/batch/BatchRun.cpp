#include "batch/BatchRun.h"

#include "batch/BatchLock.h"
#include "batch/PairJob.h"
#include "core/Error.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;

namespace zm {

namespace {
std::string duration(double s) {
    char b[32];
    const long t = std::lround(std::max(0.0, s));
    if (t >= 3600) std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, (t / 60) % 60);
    else if (t >= 60) std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
    else std::snprintf(b, sizeof b, "%lds", t);
    return b;
}

/// The records of the old manifest plus one per asked pair; returns the indices to run.
std::deque<int> mergeRecords(BatchManifest& m, const std::vector<BatchPair>& pairs, const BatchOptions& o,
                             int& skipped) {
    std::deque<int> todo;
    for (const BatchPair& p : pairs) {
        PairRecord* r = m.find(p.name());
        if (!r) {
            m.records.push_back(PairRecord{});
            r = &m.records.back();
        }
        const bool meshThere = !r->mesh.empty() && fs::exists(fs::path(o.outDir) / r->mesh);
        if (r->status == PairRecord::Status::Done && meshThere) {
            ++skipped;
            if (std::isnan(r->pair.kernelScore)) r->pair.kernelScore = p.kernelScore;
            continue;
        }
        if (r->status == PairRecord::Status::Failed && !o.retryFailed) {
            ++skipped;
            continue;
        }
        const double oldScore = r->pair.kernelScore;
        r->pair = p;
        if (std::isnan(p.kernelScore)) r->pair.kernelScore = oldScore;
        r->status = PairRecord::Status::Pending;
        todo.push_back(static_cast<int>(r - m.records.data()));
    }
    return todo;
}

int stopLevel(const BatchOptions& o) { return o.stop ? o.stop->load() : 0; }

/// The shapes of the pairs to run that manifest.csv alone labels: annotated once each (or an
/// earlier run's annotation reused) and given to their pairs. Returns the records whose
/// shape could not be annotated, with the reason.
std::map<int, std::string> annotateManifestShapes(BatchManifest& m, const std::deque<int>& todo, const BatchOptions& o) {
    std::map<std::string, AutoAnnotationResult> made;  // by mesh path
    std::map<int, std::string> failed;
    for (const int index : todo) {
        if (stopLevel(o) > 0) break;  // no pair starts now
        PairRecord& r = m.records[static_cast<std::size_t>(index)];
        r.autoAnnotated.clear();
        auto side = [&](const std::string& mesh, const std::optional<ManifestLabels>& labels, std::string& seg,
                        std::string& annotations) {
            seg.clear();
            annotations.clear();
            if (!labels || !needsAutoAnnotation(mesh)) return;
            auto it = made.find(mesh);
            if (it == made.end()) {
                it = made.emplace(mesh, autoAnnotate(o.outDir, mesh, *labels)).first;
                const AnnotatedShape& a = it->second.shape;
                if (AnnotatedShape* old = m.annotated(a.shape)) *old = a;
                else m.annotatedShapes.push_back(a);
                if (o.annotated) o.annotated(it->second);
            }
            const AutoAnnotationResult& res = it->second;
            if (!res.ok()) {
                failed.emplace(index, res.shape.error);
                return;
            }
            seg = res.segmentationPath;
            annotations = res.annotationsPath;
            r.autoAnnotated.push_back(labels->shape);
        };
        side(r.pair.base, r.pair.baseLabels, r.pair.baseSegmentation, r.pair.baseAnnotations);
        side(r.pair.animal, r.pair.animalLabels, r.pair.animalSegmentation, r.pair.animalAnnotations);
    }
    if (!made.empty()) writeBatchManifest(o.outDir, m);
    return failed;
}
}  // namespace

std::string progressText(const BatchProgress& p) {
    std::string s = "[batch] " + std::to_string(p.finished) + "/" + std::to_string(p.total) + " pairs";
    if (p.failed) s += " (" + std::to_string(p.failed) + " failed)";
    s += ", " + std::to_string(p.inFlight) + " running";
    if (p.finished > 0) {
        char rate[32];
        std::snprintf(rate, sizeof rate, "%.2f", p.pairsPerMinute);
        s += std::string(", ") + rate + " pairs/min";
    }
    if (p.secondsLeft >= 0) s += ", " + duration(p.secondsLeft) + " left";
    s += ", " + duration(p.elapsedSeconds) + " elapsed";
    return s;
}

BatchSummary runBatch(const std::vector<BatchPair>& pairs, PairExecutor& executor, const BatchOptions& o) {
    const auto t0 = std::chrono::steady_clock::now();
    std::error_code ec;
    fs::create_directories(o.outDir, ec);
    if (ec) throw IoError(o.outDir, "cannot create the output folder: " + ec.message());
    const BatchLock lock(o.outDir);

    BatchSummary s;
    s.asked = static_cast<int>(pairs.size());
    BatchManifest& m = s.manifest;
    m = readBatchManifest(o.outDir);
    m.source = o.source;
    m.designOptions = o.designOptions;
    std::deque<int> todo = mergeRecords(m, pairs, o, s.skipped);
    writeBatchManifest(o.outDir, m);
    const std::map<int, std::string> unannotated = annotateManifestShapes(m, todo, o);

    BatchProgress p;
    p.total = static_cast<int>(todo.size());
    auto report = [&](const PairRecord* last) {
        p.inFlight = executor.running();
        p.elapsedSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        p.pairsPerMinute = p.finished > 0 ? 60.0 * p.finished / p.elapsedSeconds : 0;
        p.secondsLeft = p.finished > 0 ? (p.total - p.finished) * p.elapsedSeconds / p.finished : -1;
        p.last = last;
        if (o.progress) o.progress(p);
    };
    report(nullptr);

    bool interrupted = false;
    std::map<int, int> lostWorkers;  // per record: how many workers died with it
    for (;;) {
        bool started = false;
        while (stopLevel(o) == 0 && !todo.empty() && executor.idle() > 0) {
            const int index = todo.front();
            todo.pop_front();
            PairRecord& r = m.records[static_cast<std::size_t>(index)];
            const PairFiles f = pairFiles(o.outDir, r.pair);
            if (const auto bad = unannotated.find(index); bad != unannotated.end()) {
                r.status = PairRecord::Status::Failed;
                r.error = bad->second;
                r.finishedAt = utcNow();
                ++p.finished, ++p.failed;
                writeBatchManifest(o.outDir, m);
                report(&r);
                continue;
            }
            try {
                preparePairFolder(f);
                executor.start({index, designCommand(o.zoomorph, r.pair, f, o.designOptions, o.threadsPerDesign), f.log,
                                o.timeoutSeconds});
                started = true;
            } catch (const std::exception& e) {
                r.status = PairRecord::Status::Failed;
                r.error = std::string("could not start: ") + e.what();
                r.finishedAt = utcNow();
                ++p.finished, ++p.failed;
                writeBatchManifest(o.outDir, m);
                report(&r);
            }
        }
        if (started) report(nullptr);
        if (stopLevel(o) >= 2 && !interrupted) {
            executor.interrupt();
            interrupted = true;
        }
        if (executor.running() == 0 && (todo.empty() || stopLevel(o) > 0)) break;
        if (executor.running() == 0 && executor.idle() == 0) {  // every worker lost
            s.noWorkerLeft = true;
            break;
        }
        const std::optional<PairFinished> done = executor.wait(200);
        if (!done) continue;
        PairRecord& r = m.records.at(static_cast<std::size_t>(done->record));
        if (done->workerLost) {
            ++s.workersLost;
            r.worker = done->worker;
            r.finishedAt = utcNow();
            if (++lostWorkers[done->record] >= 2) {
                r.status = PairRecord::Status::Failed;
                r.error = "its worker died twice while designing it (last: " + done->lostReason + ")";
                ++p.finished, ++p.failed;
            } else {
                r.status = PairRecord::Status::Pending;
                r.error = done->lostReason + "; the pair is run again";
                todo.push_front(done->record);
            }
            writeBatchManifest(o.outDir, m);
            report(&r);
            continue;
        }
        completeRecord(r, done->result, o.outDir);
        r.worker = done->worker;
        ++s.ran;
        if (r.status != PairRecord::Status::Pending) ++p.finished;
        if (r.status == PairRecord::Status::Failed) ++p.failed;
        writeBatchManifest(o.outDir, m);
        report(&r);
    }
    s.stopped = stopLevel(o) > 0;
    s.done = p.finished - p.failed;
    s.failed = p.failed;
    s.pending = m.count(PairRecord::Status::Pending);
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s;
}

}  // namespace zm
