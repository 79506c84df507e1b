#pragma once
// Drags the handles of a HandleOverlay with the mouse (pose editing): while enabled, a
// left press on a handle glyph grabs it (instead of orbiting the camera), moving the
// mouse moves the handle in the view plane through its position (the plane facing the
// camera), and the release reports the whole drag once (handleDragged) — the caller turns
// it into one undoable command. A press away from the handles orbits as usual.
//
// It watches the view widget's mouse events through an event filter, so the widget
// itself knows nothing about handles. press/move/release are the same steps the events
// take (tests drive them through real mouse events on the widget).
#include "render/HandleOverlay.h"

#include <QObject>
#include <QPointF>

class QWidget;

namespace zm::render {

class ShapeScene;

class HandleDragger : public QObject {
    Q_OBJECT
public:
    using Point = HandleOverlay::Point;
    /// `view` is the widget showing `scene` (the VtkOpenGLWidget); none is owned.
    HandleDragger(QWidget* view, ShapeScene* scene, HandleOverlay* overlay, QObject* parent = nullptr);

    void setEnabled(bool enabled);
    bool isEnabled() const { return enabled_; }
    bool dragging() const { return handle_ >= 0; }

    /// A handle's position on the screen, in the view's logical pixels (origin top left).
    QPointF screenPosition(int handle) const;
    /// The handle under a view position (nearest within a few pixels), or -1.
    int handleAt(const QPointF& pos) const;
    /// The scene point under `pos` on the plane through `through` facing the camera.
    Point pointOnViewPlane(const QPointF& pos, const Point& through) const;

    /// The steps of a drag; press returns false (nothing grabbed) away from the handles.
    bool press(const QPointF& pos);
    void move(const QPointF& pos);
    void release(const QPointF& pos);
    /// Abandons a drag in progress (Escape): the handle goes back.
    void cancelDrag();

signals:
    /// During a drag, at every mouse move.
    void handleMoved(int handle, const zm::render::HandleOverlay::Point& position);
    /// The drag ended with the handle moved from `from` to `to`.
    void handleDragged(int handle, const zm::render::HandleOverlay::Point& from, const zm::render::HandleOverlay::Point& to);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QWidget* view_;
    ShapeScene* scene_;
    HandleOverlay* overlay_;
    bool enabled_ = false;
    int handle_ = -1;
    Point from_{0, 0, 0};
    bool moved_ = false;
};

}  // namespace zm::render
