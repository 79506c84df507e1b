#include "render/HandleDragger.h"

#include "render/ShapeSceneImpl.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWidget>

#include <vtkCamera.h>

#include <cmath>
#include <limits>

namespace zm::render {

namespace {
constexpr double kGrabPixels = 10;  // how close (logical pixels) a press must be to a handle
}

HandleDragger::HandleDragger(QWidget* view, ShapeScene* scene, HandleOverlay* overlay, QObject* parent)
    : QObject(parent), view_(view), scene_(scene), overlay_(overlay) {
    if (view_) view_->installEventFilter(this);
}

void HandleDragger::setEnabled(bool enabled) {
    if (!enabled) cancelDrag();
    enabled_ = enabled;
    if (!enabled) overlay_->setHighlight(-1);
}

QPointF HandleDragger::screenPosition(int handle) const {
    if (!view_ || handle < 0 || handle >= overlay_->count()) return {-1, -1};
    vtkRenderer* ren = scene_->impl().renderer;
    const Point p = overlay_->position(handle);
    ren->SetWorldPoint(p[0], p[1], p[2], 1.0);
    ren->WorldToDisplay();
    double d[3];
    ren->GetDisplayPoint(d);
    const double r = view_->devicePixelRatioF();
    return {d[0] / r, view_->height() - d[1] / r};
}

int HandleDragger::handleAt(const QPointF& pos) const {
    if (!overlay_->visible()) return -1;
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int h = 0; h < overlay_->count(); ++h) {
        const QPointF s = screenPosition(h);
        const double dist = std::hypot(s.x() - pos.x(), s.y() - pos.y());
        if (dist < bestDistance) best = h, bestDistance = dist;
    }
    return bestDistance <= kGrabPixels ? best : -1;
}

HandleDragger::Point HandleDragger::pointOnViewPlane(const QPointF& pos, const Point& through) const {
    vtkRenderer* ren = scene_->impl().renderer;
    const double r = view_->devicePixelRatioF();
    const double x = pos.x() * r, y = (view_->height() - pos.y()) * r;
    // The pick ray: the display point at the near and at the far clipping plane.
    Eigen::Vector3d ends[2];
    for (int k = 0; k < 2; ++k) {
        ren->SetDisplayPoint(x, y, k);
        ren->DisplayToWorld();
        double w[4];
        ren->GetWorldPoint(w);
        if (w[3] == 0) return through;
        ends[k] = Eigen::Vector3d(w[0], w[1], w[2]) / w[3];
    }
    double n[3];
    ren->GetActiveCamera()->GetDirectionOfProjection(n);
    const Eigen::Vector3d normal(n[0], n[1], n[2]), c(through[0], through[1], through[2]);
    const Eigen::Vector3d dir = ends[1] - ends[0];
    const double denom = normal.dot(dir);
    if (std::abs(denom) < 1e-12) return through;
    const Eigen::Vector3d hit = ends[0] + dir * (normal.dot(c - ends[0]) / denom);
    return {hit.x(), hit.y(), hit.z()};
}

bool HandleDragger::press(const QPointF& pos) {
    if (!enabled_ || dragging()) return false;
    const int h = handleAt(pos);
    if (h < 0) return false;
    handle_ = h;
    from_ = overlay_->position(h);
    moved_ = false;
    overlay_->setHighlight(h);
    if (view_) view_->setCursor(Qt::ClosedHandCursor);
    return true;
}

void HandleDragger::move(const QPointF& pos) {
    if (!dragging()) return;
    // The plane through the handle's start: the handle follows the mouse exactly.
    const Point p = pointOnViewPlane(pos, from_);
    moved_ = true;
    overlay_->moveHandle(handle_, p);
    emit handleMoved(handle_, p);
}

void HandleDragger::release(const QPointF& pos) {
    if (!dragging()) return;
    move(pos);
    const int h = handle_;
    const Point to = overlay_->position(h);
    handle_ = -1;
    if (view_) view_->setCursor(Qt::OpenHandCursor);
    if (moved_ && to != from_) emit handleDragged(h, from_, to);
}

void HandleDragger::cancelDrag() {
    if (!dragging()) return;
    overlay_->moveHandle(handle_, from_);
    handle_ = -1;
    if (view_) view_->unsetCursor();
}

bool HandleDragger::eventFilter(QObject* watched, QEvent* event) {
    if (watched != view_ || !enabled_) return QObject::eventFilter(watched, event);
    switch (event->type()) {
        case QEvent::MouseButtonPress:
        case QEvent::MouseButtonDblClick: {
            auto* e = static_cast<QMouseEvent*>(event);
            if (e->button() == Qt::LeftButton && press(e->position())) return true;  // grabbed: no orbit
            break;
        }
        case QEvent::MouseMove: {
            auto* e = static_cast<QMouseEvent*>(event);
            if (dragging()) {
                move(e->position());
                return true;
            }
            const int h = handleAt(e->position());  // hover feedback
            overlay_->setHighlight(h);
            if (h >= 0) view_->setCursor(Qt::OpenHandCursor);
            else view_->unsetCursor();
            break;
        }
        case QEvent::MouseButtonRelease: {
            auto* e = static_cast<QMouseEvent*>(event);
            if (dragging() && e->button() == Qt::LeftButton) {
                release(e->position());
                return true;
            }
            break;
        }
        case QEvent::KeyPress:
            if (dragging() && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
                cancelDrag();
                return true;
            }
            break;
        default: break;
    }
    return QObject::eventFilter(watched, event);
}

}  // namespace zm::render
