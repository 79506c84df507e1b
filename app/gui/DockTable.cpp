#include "gui/DockTable.h"

namespace zm::gui {

const std::vector<DockSpec>& studioDocks() {
    static const std::vector<DockSpec> table{
        {QStringLiteral("library"), Qt::LeftDockWidgetArea, {}, false, true},
        {QStringLiteral("batch"), Qt::LeftDockWidgetArea, QStringLiteral("library"), true, false},
        {QStringLiteral("design"), Qt::RightDockWidgetArea, {}, false, true},
        {QStringLiteral("labels"), Qt::RightDockWidgetArea, QStringLiteral("design"), false, false},
        {QStringLiteral("log"), Qt::BottomDockWidgetArea, {}, false, true},
        {QStringLiteral("undo"), Qt::BottomDockWidgetArea, QStringLiteral("log"), false, false},
        {QStringLiteral("monitor"), Qt::BottomDockWidgetArea, QStringLiteral("undo"), false, false},
    };
    return table;
}

QStringList studioDockIds() {
    QStringList ids;
    for (const DockSpec& d : studioDocks()) ids << d.id;
    return ids;
}

const DockSpec* findStudioDock(const QString& id) {
    for (const DockSpec& d : studioDocks())
        if (d.id == id) return &d;
    return nullptr;
}

}  // namespace zm::gui
