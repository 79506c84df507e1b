#pragma once
// When a control's change folds into its previous undo step: while the designer keeps
// editing the same spin box (arrow clicks or keys held, the mouse wheel), one undo step for
// the whole edit, not one per tick. The edit ends when the control reports editingFinished
// (Enter, focus leaves it), when another control tracked here changes, or when the undo
// stack moved in between (an undo, a redo, any other edit): the next change is a new step.
// The document's commands merge only with a command of the same setting (QUndoCommand::id
// and mergeWith), so a wrong guess here can never fold two different settings together.
//
//     const bool merge = edits_.continues(spin);
//     doc_->setSeed(value, merge);
//     edits_.changed(spin);
#include <QAbstractSpinBox>
#include <QObject>
#include <QPointer>
#include <QUndoStack>

namespace zm::gui {

class EditMerge {
public:
    explicit EditMerge(QUndoStack* stack) : stack_(stack) {}

    /// Ends the control's edit when it reports editingFinished (call once per spin box).
    void track(QAbstractSpinBox* spin) {
        QObject::connect(spin, &QAbstractSpinBox::editingFinished, spin, [this, spin] { finish(spin); });
    }
    /// Whether a change of `control` now continues its edit (merge into the previous step).
    bool continues(const QObject* control) const {
        return control && control == current_ && stack_ && stack_->index() == index_ && stack_->index() == stack_->count();
    }
    /// After the change was handed to the document: `control` is the one being edited.
    void changed(const QObject* control) {
        current_ = control;
        index_ = stack_ ? stack_->index() : -1;
    }
    void finish(const QObject* control) {
        if (current_ == control) current_ = nullptr;
    }

private:
    QPointer<QUndoStack> stack_;
    const QObject* current_ = nullptr;
    int index_ = -1;
};

}  // namespace zm::gui
