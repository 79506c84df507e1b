#include "gui/MonitorDock.h"

#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace zm::gui {

EnergyPlot::EnergyPlot(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("energyPlot"));
    setMinimumSize(200, 120);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void EnergyPlot::setValues(std::vector<double> values) {
    values_ = std::move(values);
    update();
}

void EnergyPlot::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    const QRectF area = QRectF(rect()).adjusted(56, 10, -12, -26);
    p.setPen(palette().color(QPalette::Mid));
    p.drawRect(area);
    std::vector<double> finite;
    for (double v : values_)
        if (std::isfinite(v)) finite.push_back(v);
    p.setPen(palette().color(QPalette::Text));
    if (finite.empty()) {
        p.drawText(area, Qt::AlignCenter, tr("No refinement yet"));
        return;
    }
    double lo = *std::min_element(finite.begin(), finite.end());
    double hi = *std::max_element(finite.begin(), finite.end());
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
        lo -= 0.5;
        hi += 0.5;
    }
    const int n = static_cast<int>(values_.size());
    auto at = [&](int i, double v) {
        const double x = area.left() + (n > 1 ? area.width() * i / (n - 1) : area.width() / 2);
        const double y = area.bottom() - area.height() * (v - lo) / (hi - lo);
        return QPointF(x, y);
    };
    p.drawText(QRectF(0, area.top() - 6, area.left() - 4, 14), Qt::AlignRight, QString::number(hi, 'g', 4));
    p.drawText(QRectF(0, area.bottom() - 8, area.left() - 4, 14), Qt::AlignRight, QString::number(lo, 'g', 4));
    p.drawText(QRectF(area.left(), area.bottom() + 4, area.width(), 16), Qt::AlignCenter,
               tr("generation (1 – %1), best E(φ, w)").arg(n));
    QPainterPath path;
    bool started = false;
    for (int i = 0; i < n; ++i) {
        if (!std::isfinite(values_[static_cast<std::size_t>(i)])) continue;
        const QPointF q = at(i, values_[static_cast<std::size_t>(i)]);
        if (!started) path.moveTo(q);
        else path.lineTo(q);
        started = true;
    }
    p.setPen(QPen(QColor(40, 110, 200), 2));
    p.drawPath(path);
    if (n == 1) p.drawEllipse(at(0, values_[0]), 3, 3);
}

MonitorDock::MonitorDock(QWidget* parent) : QDockWidget(tr("Optimisation Monitor"), parent) {
    setObjectName(QStringLiteral("monitorDock"));
    auto* w = new QWidget(this);
    auto* v = new QVBoxLayout(w);
    caption_ = new QLabel(tr("Run a design to see the energy per refinement generation."), w);
    caption_->setObjectName(QStringLiteral("monitorCaption"));
    caption_->setWordWrap(true);
    plot_ = new EnergyPlot(w);
    v->addWidget(caption_);
    v->addWidget(plot_, 1);
    setWidget(w);
}

void MonitorDock::setHistory(std::vector<double> history, const QString& stage) {
    if (!stage.isEmpty()) caption_->setText(stage);
    plot_->setValues(std::move(history));
}

void MonitorDock::clear(const QString& message) {
    plot_->setValues({});
    caption_->setText(message.isEmpty() ? tr("Run a design to see the energy per refinement generation.") : message);
}

}  // namespace zm::gui
