#pragma once
// The Optimisation monitor dock: the best energy E(φ, w) per refinement generation of
// the running design, plotted live (and the last run's curve afterwards).
#include <QDockWidget>

#include <vector>

class QLabel;

namespace zm::gui {

class EnergyPlot : public QWidget {
    Q_OBJECT
public:
    explicit EnergyPlot(QWidget* parent = nullptr);
    void setValues(std::vector<double> values);
    const std::vector<double>& values() const { return values_; }
    QSize sizeHint() const override { return {320, 180}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::vector<double> values_;
};

class MonitorDock : public QDockWidget {
    Q_OBJECT
public:
    explicit MonitorDock(QWidget* parent = nullptr);
    /// Best energy per generation so far; `stage` is shown above the plot.
    void setHistory(std::vector<double> history, const QString& stage = {});
    void clear(const QString& message = {});
    const std::vector<double>& history() const { return plot_->values(); }
    EnergyPlot* plot() const { return plot_; }

private:
    EnergyPlot* plot_;
    QLabel* caption_;
};

}  // namespace zm::gui
