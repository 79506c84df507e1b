#pragma once
// The undoable commands of the project document. Create them through the
// ProjectDocument edit methods, which validate the arguments and push them; each
// command's text is what the Undo History shows.
#include "document/ProjectDocument.h"

#include <QUndoCommand>

#include <map>
#include <memory>
#include <optional>

namespace zm::doc {

enum class ShapeRoleSlot { Base, Animal };

class AddShapeCommand : public QUndoCommand {
public:
    AddShapeCommand(ProjectDocument* doc, ProjectShape shape, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    ProjectDocument* doc_;
    ProjectShape shape_;
};

class RemoveShapeCommand : public QUndoCommand {
public:
    RemoveShapeCommand(ProjectDocument* doc, const QString& id);
    void redo() override;
    void undo() override;

private:
    ProjectDocument* doc_;
    QString id_;
    ProjectShape removed_;
    int index_ = -1;
    bool wasBase_ = false, wasAnimal_ = false;
};

class SelectShapeCommand : public QUndoCommand {
public:
    SelectShapeCommand(ProjectDocument* doc, ShapeRoleSlot slot, const QString& newId, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    void apply(const QString& id);
    ProjectDocument* doc_;
    ShapeRoleSlot slot_;
    QString old_, new_;
};

class SetWeightCommand : public QUndoCommand {
public:
    static constexpr int kId = 0x5a01;
    SetWeightCommand(ProjectDocument* doc, const QString& term, double oldValue, double newValue, bool mergeable);
    void redo() override;
    void undo() override;
    int id() const override { return kId; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void updateText();
    ProjectDocument* doc_;
    QString term_;
    double old_, new_;
    bool mergeable_;
};

/// Uses an energy term in designs or not. `old` unset: the term was at its default-on
/// (undo brings the default back, not a copy of it).
class SetTermEnabledCommand : public QUndoCommand {
public:
    SetTermEnabledCommand(ProjectDocument* doc, const QString& term, std::optional<bool> old, bool enabled);
    void redo() override;
    void undo() override;

private:
    ProjectDocument* doc_;
    QString term_;
    std::optional<bool> old_;
    bool new_;
};

/// Sets one parameter of an energy term. `old` unset: the parameter was at its declared
/// default, which undo restores exactly (the value is then not handed to a run).
/// `mergeable`: folds into the previous command of the same parameter (a spin-box edit).
class SetTermParameterCommand : public QUndoCommand {
public:
    static constexpr int kId = 0x5a02;
    SetTermParameterCommand(ProjectDocument* doc, const QString& term, const QString& name, std::optional<double> old,
                            double value, bool mergeable = false);
    void redo() override;
    void undo() override;
    int id() const override { return kId; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void updateText();
    ProjectDocument* doc_;
    QString term_, name_;
    std::optional<double> old_;
    double new_;
    bool mergeable_;
};

/// Changes one run setting (RunSettings.h): `old` and `next` differ in `which` only.
/// `mergeable`: folds into the previous command of the same setting (a spin-box edit).
class SetRunSettingCommand : public QUndoCommand {
public:
    static constexpr int kId = 0x5a03;
    SetRunSettingCommand(ProjectDocument* doc, RunSetting which, const RunSettings& old, const RunSettings& next,
                         bool mergeable = false);
    void redo() override;
    void undo() override;
    int id() const override { return kId; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void updateText();
    ProjectDocument* doc_;
    RunSetting which_;
    RunSettings old_, new_;
    bool mergeable_;
    int segment_ = -1;  ///< RemoveBaseSegments: the segment added or taken out (for the text)
};

/// Changes one segment's info (name, VDR label, salience).
class SetSegmentCommand : public QUndoCommand {
public:
    SetSegmentCommand(ProjectDocument* doc, const QString& shapeId, int segment, const SegmentInfo& newInfo,
                      const QString& text);
    void redo() override;
    void undo() override;

private:
    ProjectDocument* doc_;
    QString shapeId_;
    int segment_;
    SegmentInfo old_, new_;
    bool existed_ = true;
};

class SetUpAxisCommand : public QUndoCommand {
public:
    SetUpAxisCommand(ProjectDocument* doc, const QString& shapeId, const UpAxis& up);
    void redo() override;
    void undo() override;

private:
    ProjectDocument* doc_;
    QString shapeId_;
    UpAxis old_, new_;
};

class PaintFacesCommand : public QUndoCommand {
public:
    PaintFacesCommand(ProjectDocument* doc, const QString& shapeId, const QVector<int>& faces, int segment);
    void redo() override;
    void undo() override;

private:
    ProjectDocument* doc_;
    QString shapeId_;
    std::map<int, int> oldSegments_;  ///< face -> segment before
    int segment_;
    bool createdSegment_ = false;
    bool wasEdited_ = false;
};

/// Sets or removes the design result.
class SetResultCommand : public QUndoCommand {
public:
    SetResultCommand(ProjectDocument* doc, std::shared_ptr<const DesignResult> result);
    void redo() override;
    void undo() override;

private:
    ProjectDocument* doc_;
    std::shared_ptr<const DesignResult> old_, new_;
};

/// Replaces the design set-up (further animals, pinned handles).
class SetDesignSetupCommand : public QUndoCommand {
public:
    SetDesignSetupCommand(ProjectDocument* doc, DesignSetup setup, const QString& text);
    void redo() override;
    void undo() override;

private:
    ProjectDocument* doc_;
    DesignSetup old_, new_;
};

/// Paints visual salience (Section 6.3) onto faces: each face's override is set so that
/// Shape::faceSalient(f) == salient (an override that only repeats its segment's salience
/// is dropped). The design's salience energy E_s (Eq. 6) reads the same faceSalient.
/// Build it, check changes(), then push it on the document's undo stack.
class PaintSalienceCommand : public QUndoCommand {
public:
    PaintSalienceCommand(ProjectDocument* doc, const QString& shapeId, const QVector<int>& faces, bool salient);
    /// How many faces change (0: pushing it would do nothing).
    int changes() const { return static_cast<int>(before_.size()); }
    void redo() override;
    void undo() override;

private:
    void apply(bool forward);
    ProjectDocument* doc_;
    QString shapeId_;
    std::map<int, std::optional<FaceOverride>> before_, after_;  ///< face -> override (none: absent)
};

/// Accepts (replaces the shape's segmentation and annotations with the suggestion) or
/// discards a suggested annotation; undo restores the shape and brings the suggestion back.
class AcceptSuggestionCommand : public QUndoCommand {
public:
    AcceptSuggestionCommand(ProjectDocument* doc, const QString& shapeId,
                            std::shared_ptr<const AnnotationSuggestion> suggestion, bool accept,
                            QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    ProjectDocument* doc_;
    QString shapeId_;
    std::shared_ptr<const AnnotationSuggestion> suggestion_;
    bool accept_;
    std::vector<int> oldSegments_;
    ShapeAnnotations oldAnnotations_;
    bool oldEdited_ = false;
    bool oldDeformerEdited_ = false;
};

}  // namespace zm::doc
