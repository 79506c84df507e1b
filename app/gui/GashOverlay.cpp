#include "gui/GashOverlay.h"

#include "document/DesignSession.h"
#include "document/EnergyJob.h"
#include "document/Log.h"
#include "document/ProjectDocument.h"
#include "render/ShapeScene.h"

#include <QAction>
#include <QPointer>
#include <QtConcurrent>

#include <chrono>

namespace zm::gui {

GashOverlay::GashOverlay(doc::ProjectDocument* document, render::ShapeScene* scene,
                         std::shared_ptr<doc::PluginService> plugins, QAction* toggle, QObject* parent)
    : QObject(parent), doc_(document), scene_(scene), plugins_(std::move(plugins)), toggle_(toggle) {
    connect(doc_, &doc::ProjectDocument::resultChanged, this, &GashOverlay::update);
    connect(toggle_, &QAction::toggled, this, [this](bool on) {
        scene_->setGashCurvesVisible(on);
        if (on) update();
    });
    scene_->setGashCurvesVisible(toggle_->isChecked());
}

GashOverlay::~GashOverlay() { ++generation_; }

void GashOverlay::update() {
    const int generation = ++generation_;
    const doc::DesignResult* r = doc_->result();
    std::shared_ptr<doc::DesignSession> session = r ? r->session : nullptr;
    if (!r || !session || !session->problem) {
        curves_.reset();
        scene_->setGashCurves({});
        running_ = false;
        if (r) emit curvesChanged(-1, tr("Gash curves need the design run behind the result: run the design again "
                                         "(a reopened project keeps only the merged object)."));
        return;
    }
    scene_->setGashCurves({});  // the old result's curves are stale now
    curves_.reset();
    if (!toggle_->isChecked()) return;  // computed when switched on
    running_ = true;
    QPointer<GashOverlay> self(this);
    auto plugins = plugins_;
    (void)QtConcurrent::run([self, plugins, session, generation] {
        std::shared_ptr<GashCurves> curves;
        QString error;
        const auto t0 = std::chrono::steady_clock::now();
        try {
            curves = std::make_shared<GashCurves>(computeGashCurves(*session, plugins->host(), plugins->mutex()));
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        QMetaObject::invokeMethod(
            self.data(),
            [self, curves, error, generation, seconds] {
                if (!self || generation != self->generation_) return;  // a newer result is on its way
                self->running_ = false;
                if (!curves) {
                    doc::Log::warning(tr("Gash curves could not be computed: %1").arg(error));
                    emit self->curvesChanged(-1, error);
                    return;
                }
                self->curves_ = curves;
                std::vector<std::array<double, 3>> ends;
                ends.reserve(2 * curves->segments.size());
                for (const CurveSegment& s : curves->segments) {
                    ends.push_back({s.a.x(), s.a.y(), s.a.z()});
                    ends.push_back({s.b.x(), s.b.y(), s.b.z()});
                }
                self->scene_->setGashCurves(ends);
                const int n = static_cast<int>(curves->segments.size());
                doc::Log::info(tr("Gash curves: %n segment(s), total length %1 (%2 s)", nullptr, n)
                                   .arg(curves->length(), 0, 'g', 4)
                                   .arg(seconds, 0, 'f', 2));
                emit self->curvesChanged(n, QString());
            },
            Qt::QueuedConnection);
    });
}

}  // namespace zm::gui
