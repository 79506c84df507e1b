#pragma once
// The studio's docks in one table (issue 15: "one table feeds the docks, the Docks menu,
// raiseDock and --dock"): each dock's id, where it starts, the dock it shares a tab group
// with, and whether it starts hidden or in front. MainWindow builds the docks from it and
// places them; the Docks menu, raiseDock(), Reset Layout and the `--dock` option
// (StudioOptions) read it, so a new dock is one row here plus its factory in MainWindow.
#include <QString>
#include <QStringList>
#include <Qt>

#include <vector>

namespace zm::gui {

struct DockSpec {
    QString id;                     ///< raiseDock(id), `--dock id`; also the widget's objectName stem
    Qt::DockWidgetArea area;
    QString tabbedWith;             ///< id of an earlier dock in the same area; empty: its own group
    bool startsHidden = false;      ///< shown on demand (the Batch dock: File ▸ Open Batch)
    bool inFront = false;           ///< the tab raised in its group at start and on Reset Layout
};

/// In creation order: the Docks menu lists them in this order.
const std::vector<DockSpec>& studioDocks();

/// The ids of studioDocks(), in order.
QStringList studioDockIds();

/// The spec with this id, or nullptr.
const DockSpec* findStudioDock(const QString& id);

}  // namespace zm::gui
