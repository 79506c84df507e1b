#pragma once
// The Labels dock: the annotations of the base or the animal. A table of segments (name,
// VDR zone and distance, salience), the up axis, and face painting: with "Paint faces" on,
// dragging over the shape in the view assigns the faces under the brush to the chosen
// segment (one undo step per stroke). The brush can instead paint salience (Section 6.3):
// faces marked salient or not salient through per-face overrides, which the next design's
// salience energy E_s (Eq. 6) uses; the view then colours by salience. Clicking a face in
// the view selects its segment. Below, the suggested annotation of the shape (issue 16,
// SuggestionPanel.h): what the automatic annotation proposes, to accept or discard.
#include "render/SceneTypes.h"

#include <QDockWidget>

class QComboBox;
class QLabel;
class QSlider;
class QScrollArea;
class QSpinBox;
class QStackedWidget;
class QTableView;
class QToolButton;

namespace zm::doc {
class ProjectDocument;
}

namespace zm::gui {

class SegmentTableModel;
class SuggestionPanel;

class LabelsDock : public QDockWidget {
    Q_OBJECT
public:
    LabelsDock(doc::ProjectDocument* document, QWidget* parent = nullptr);

    /// Which shape is edited: render::BaseSlot or render::AnimalSlot.
    int targetSlot() const;
    void setTargetSlot(int slot);
    QString targetShapeId() const;

    QTableView* table() const { return table_; }
    SegmentTableModel* model() const { return model_; }
    QComboBox* upAxisBox() const { return up_; }
    /// The suggested annotation of the edited shape (SuggestionPanel.h).
    SuggestionPanel* suggestionPanel() const { return suggestion_; }
    /// The dock's two pages: the shape's segments and tools, or the suggestion.
    void showSuggestion();
    void showSegments();
    bool suggestionShown() const;

    /// What the brush paints: faces into a segment, or salience.
    enum class BrushTarget { Segment, Salient, NotSalient };
    BrushTarget brushTarget() const;
    void setBrushTarget(BrushTarget target);
    QComboBox* brushTargetBox() const { return brush_; }

    /// The tool: the brush (faces within its radius) or fill (the connected region of the
    /// clicked face's segment, gui/FaceFill.h).
    bool fillTool() const;
    void setFillTool(bool on);

    bool paintMode() const;
    void setPaintMode(bool on);
    int paintSegment() const;
    QSpinBox* segmentBox() const { return segment_; }
    /// Brush radius as a fraction of the shape's bounding-box diagonal.
    double brushRadius() const;

    /// Selects the table row of the segment of `face` (after a pick in the view).
    void selectFace(int slot, int face);

signals:
    /// The segment selected in the table (for highlighting in the view); -1 = none.
    void highlightChanged(int slot, int segment);
    void paintModeChanged(bool on);
    /// Painting salience was switched on or off (the view shows salience meanwhile).
    void salienceBrushChanged(bool on);

private:
    void updateTargets();
    void updateShapeInfo();

    doc::ProjectDocument* doc_;
    QComboBox* target_;
    QLabel* info_;
    QComboBox* up_;
    QTableView* table_;
    SegmentTableModel* model_;
    QToolButton* paint_;
    QComboBox* brush_;
    QComboBox* tool_;
    QSpinBox* segment_;
    QSlider* radius_;
    QLabel* radiusLabel_;
    QStackedWidget* pages_;
    QToolButton* suggestionToggle_;
    QScrollArea* suggestionPage_;
    SuggestionPanel* suggestion_;
};

}  // namespace zm::gui
