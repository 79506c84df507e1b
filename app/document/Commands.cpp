#include "document/Commands.h"

#include "document/DesignTerms.h"

#include <QCoreApplication>
#include <QUndoStack>

#include <algorithm>

namespace zm::doc {

/// The commands' access to the document's raw state; every change emits its signal.
class DocumentEditor {
public:
    static ProjectShape* shape(ProjectDocument* d, const QString& id) { return d->findMutable(id); }
    static std::vector<ProjectShape>& shapes(ProjectDocument* d) { return d->contents_.shapes; }
    static void insert(ProjectDocument* d, int index, ProjectShape s) {
        auto& v = d->contents_.shapes;
        index = std::clamp(index, 0, static_cast<int>(v.size()));
        v.insert(v.begin() + index, std::move(s));
        emit d->shapesChanged();
    }
    static ProjectShape take(ProjectDocument* d, const QString& id, int* index) {
        auto& v = d->contents_.shapes;
        for (std::size_t i = 0; i < v.size(); ++i)
            if (v[i].id == id) {
                ProjectShape s = std::move(v[i]);
                v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
                if (index) *index = static_cast<int>(i);
                emit d->shapesChanged();
                return s;
            }
        return {};
    }
    static void setBase(ProjectDocument* d, const QString& id) {
        if (d->contents_.baseId == id) return;
        d->contents_.baseId = id;
        emit d->baseChanged(id);
    }
    static void setAnimal(ProjectDocument* d, const QString& id) {
        if (d->contents_.animalId == id) return;
        d->contents_.animalId = id;
        emit d->animalChanged(id);
    }
    static void setWeight(ProjectDocument* d, const QString& term, double v) {
        d->contents_.weights[term] = v;
        emit d->weightChanged(term, v);
    }
    static void setTermEnabled(ProjectDocument* d, const QString& term, std::optional<bool> on) {
        if (on) d->contents_.termsEnabled[term] = *on;
        else d->contents_.termsEnabled.remove(term);
        emit d->termEnabledChanged(term, d->termEnabled(term));
    }
    static void setTermParameter(ProjectDocument* d, const QString& term, const QString& name, std::optional<double> v) {
        auto& values = d->contents_.termParameters;
        if (v) {
            values[term][name] = *v;
        } else if (auto it = values.find(term); it != values.end()) {
            it->remove(name);
            if (it->isEmpty()) values.erase(it);
        }
        emit d->termParameterChanged(term, name);
    }
    static void setRunSettings(ProjectDocument* d, RunSetting which, const RunSettings& r) {
        d->contents_.run = r;
        emit d->runSettingChanged(which);
    }
    static void edited(ProjectDocument* d, const QString& id) { emit d->shapeEdited(id); }
    static void setResult(ProjectDocument* d, std::shared_ptr<const DesignResult> r) {
        d->contents_.result = std::move(r);
        emit d->resultChanged();
    }
    static void setSetup(ProjectDocument* d, const DesignSetup& s) {
        d->contents_.setup = s;
        emit d->designSetupChanged();
    }
    static void setSuggestion(ProjectDocument* d, const QString& id, std::shared_ptr<const AnnotationSuggestion> s) {
        if (s) d->suggestions_[id] = std::move(s);
        else d->suggestions_.remove(id);
        emit d->suggestionChanged(id);
    }
    static void segmentationEdited(ProjectDocument* d, const QString& id) {
        emit d->segmentationEdited(id);
        emit d->shapeEdited(id);
    }
};

namespace {
QString tr(const char* text, const char* disambiguation = nullptr, int n = -1) {
    return QCoreApplication::translate("zm::doc::Commands", text, disambiguation, n);
}

QString shapeName(ProjectDocument* doc, const QString& id) {
    const zm::Shape* s = doc->shape(id);
    return s ? QString::fromStdString(s->name) : id;
}
}  // namespace

// ---- AddShapeCommand

AddShapeCommand::AddShapeCommand(ProjectDocument* doc, ProjectShape shape, QUndoCommand* parent)
    : QUndoCommand(parent), doc_(doc), shape_(std::move(shape)) {
    setText(tr("Open %1").arg(QString::fromStdString(shape_.shape->name)));
}

void AddShapeCommand::redo() { DocumentEditor::insert(doc_, static_cast<int>(DocumentEditor::shapes(doc_).size()), shape_); }

void AddShapeCommand::undo() { shape_ = DocumentEditor::take(doc_, shape_.id, nullptr); }

// ---- RemoveShapeCommand

RemoveShapeCommand::RemoveShapeCommand(ProjectDocument* doc, const QString& id) : doc_(doc), id_(id) {
    setText(tr("Close %1").arg(shapeName(doc, id)));
}

void RemoveShapeCommand::redo() {
    wasBase_ = doc_->baseId() == id_;
    wasAnimal_ = doc_->animalId() == id_;
    if (wasBase_) DocumentEditor::setBase(doc_, {});
    if (wasAnimal_) DocumentEditor::setAnimal(doc_, {});
    removed_ = DocumentEditor::take(doc_, id_, &index_);
}

void RemoveShapeCommand::undo() {
    DocumentEditor::insert(doc_, index_, removed_);
    if (wasBase_) DocumentEditor::setBase(doc_, id_);
    if (wasAnimal_) DocumentEditor::setAnimal(doc_, id_);
}

// ---- SelectShapeCommand

SelectShapeCommand::SelectShapeCommand(ProjectDocument* doc, ShapeRoleSlot slot, const QString& newId, QUndoCommand* parent)
    : QUndoCommand(parent), doc_(doc), slot_(slot), new_(newId) {
    old_ = slot == ShapeRoleSlot::Base ? doc->baseId() : doc->animalId();
    if (newId.isEmpty())
        setText(slot == ShapeRoleSlot::Base ? tr("Clear the base") : tr("Clear the animal"));
    else
        setText(slot == ShapeRoleSlot::Base ? tr("Use %1 as the base").arg(shapeName(doc, newId))
                                            : tr("Use %1 as the animal").arg(shapeName(doc, newId)));
}

void SelectShapeCommand::apply(const QString& id) {
    if (slot_ == ShapeRoleSlot::Base) DocumentEditor::setBase(doc_, id);
    else DocumentEditor::setAnimal(doc_, id);
}
void SelectShapeCommand::redo() { apply(new_); }
void SelectShapeCommand::undo() { apply(old_); }

// ---- SetWeightCommand

SetWeightCommand::SetWeightCommand(ProjectDocument* doc, const QString& term, double oldValue, double newValue,
                                   bool mergeable)
    : doc_(doc), term_(term), old_(oldValue), new_(newValue), mergeable_(mergeable) {
    updateText();
}

void SetWeightCommand::updateText() {
    setText(tr("Set weight of %1 to %2").arg(termLabel(term_)).arg(new_, 0, 'g', 4));
}

void SetWeightCommand::redo() { DocumentEditor::setWeight(doc_, term_, new_); }
void SetWeightCommand::undo() { DocumentEditor::setWeight(doc_, term_, old_); }

bool SetWeightCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = dynamic_cast<const SetWeightCommand*>(other);
    if (!o || !o->mergeable_ || o->term_ != term_) return false;
    new_ = o->new_;
    updateText();
    if (new_ == old_) setObsolete(true);
    return true;
}

// ---- SetTermEnabledCommand

SetTermEnabledCommand::SetTermEnabledCommand(ProjectDocument* doc, const QString& term, std::optional<bool> old, bool enabled)
    : doc_(doc), term_(term), old_(old), new_(enabled) {
    setText(enabled ? tr("Use %1 in the design").arg(termLabel(term)) : tr("Leave %1 out of the design").arg(termLabel(term)));
}

void SetTermEnabledCommand::redo() { DocumentEditor::setTermEnabled(doc_, term_, new_); }
void SetTermEnabledCommand::undo() { DocumentEditor::setTermEnabled(doc_, term_, old_); }

// ---- SetTermParameterCommand

SetTermParameterCommand::SetTermParameterCommand(ProjectDocument* doc, const QString& term, const QString& name,
                                                 std::optional<double> old, double value, bool mergeable)
    : doc_(doc), term_(term), name_(name), old_(old), new_(value), mergeable_(mergeable) {
    updateText();
}

void SetTermParameterCommand::updateText() {
    QString label = name_;
    const QList<DesignTerm> terms = designTerms();
    if (const DesignTerm* t = findTerm(terms, term_))
        if (const sdk::ParameterSpec* spec = findParameter(*t, name_); spec && !spec->label.empty())
            label = QString::fromStdString(spec->label);
    setText(tr("Set %1 of %2 to %3").arg(label, termLabel(term_)).arg(new_, 0, 'g', 6));
}

void SetTermParameterCommand::redo() { DocumentEditor::setTermParameter(doc_, term_, name_, new_); }
void SetTermParameterCommand::undo() { DocumentEditor::setTermParameter(doc_, term_, name_, old_); }

bool SetTermParameterCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = dynamic_cast<const SetTermParameterCommand*>(other);
    if (!o || !o->mergeable_ || o->term_ != term_ || o->name_ != name_) return false;
    new_ = o->new_;
    updateText();
    if (old_ && *old_ == new_) setObsolete(true);  // back where the edit started
    return true;
}

// ---- SetRunSettingCommand

SetRunSettingCommand::SetRunSettingCommand(ProjectDocument* doc, RunSetting which, const RunSettings& old,
                                           const RunSettings& next, bool mergeable)
    : doc_(doc), which_(which), old_(old), new_(next), mergeable_(mergeable) {
    if (which == RunSetting::RemoveBaseSegments) {
        const QList<int>& a = old.removeBaseSegments;
        const QList<int>& b = next.removeBaseSegments;
        for (int s : a.size() > b.size() ? a : b)
            if (!(a.size() > b.size() ? b : a).contains(s)) segment_ = s;
    }
    updateText();
}

void SetRunSettingCommand::updateText() {
    const RunSettings& r = new_;
    switch (which_) {
        case RunSetting::ProxyFaces: setText(tr("Set proxy faces to %1").arg(r.proxyFaces)); break;
        case RunSetting::Generations: setText(tr("Set generations to %1").arg(r.generations)); break;
        case RunSetting::Seed: setText(tr("Set seed to %1").arg(r.seed)); break;
        case RunSetting::PlacementsCompete:
            setText(r.placementsCompete ? tr("Let placements compete") : tr("Use placements only as the fallback"));
            break;
        case RunSetting::LimbAlignment: setText(tr("Set limb alignment to %1").arg(r.limbAlignment)); break;
        case RunSetting::AutomaticRemovals:
            setText(r.automaticRemovals ? tr("Remove covered base segments automatically")
                                        : tr("Keep covered base segments"));
            break;
        case RunSetting::RemoveBaseSegments:
            setText(r.removeBaseSegments.contains(segment_) ? tr("Remove base segment %1").arg(segment_)
                                                            : tr("Keep base segment %1").arg(segment_));
            break;
    }
}

void SetRunSettingCommand::redo() { DocumentEditor::setRunSettings(doc_, which_, new_); }
void SetRunSettingCommand::undo() { DocumentEditor::setRunSettings(doc_, which_, old_); }

bool SetRunSettingCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = dynamic_cast<const SetRunSettingCommand*>(other);
    if (!o || !o->mergeable_ || o->which_ != which_) return false;
    new_ = o->new_;
    updateText();
    if (new_ == old_) setObsolete(true);  // back where the edit started
    return true;
}

// ---- SetSegmentCommand

SetSegmentCommand::SetSegmentCommand(ProjectDocument* doc, const QString& shapeId, int segment,
                                     const SegmentInfo& newInfo, const QString& text)
    : doc_(doc), shapeId_(shapeId), segment_(segment), new_(newInfo) {
    setText(text);
    if (const zm::Shape* s = doc->shape(shapeId)) {
        auto it = s->annotations.segments.find(segment);
        existed_ = it != s->annotations.segments.end();
        if (existed_) old_ = it->second;
    }
}

void SetSegmentCommand::redo() {
    if (ProjectShape* p = DocumentEditor::shape(doc_, shapeId_)) {
        p->shape->annotations.segments[segment_] = new_;
        DocumentEditor::edited(doc_, shapeId_);
    }
}

void SetSegmentCommand::undo() {
    if (ProjectShape* p = DocumentEditor::shape(doc_, shapeId_)) {
        if (existed_) p->shape->annotations.segments[segment_] = old_;
        else p->shape->annotations.segments.erase(segment_);
        DocumentEditor::edited(doc_, shapeId_);
    }
}

// ---- SetUpAxisCommand

SetUpAxisCommand::SetUpAxisCommand(ProjectDocument* doc, const QString& shapeId, const UpAxis& up)
    : doc_(doc), shapeId_(shapeId), new_(up) {
    if (const zm::Shape* s = doc->shape(shapeId)) old_ = s->annotations.up;
    setText(tr("Set up axis of %1 to %2").arg(shapeName(doc, shapeId), QString::fromStdString(up.toString())));
}

void SetUpAxisCommand::redo() {
    if (ProjectShape* p = DocumentEditor::shape(doc_, shapeId_)) {
        p->shape->annotations.up = new_;
        DocumentEditor::edited(doc_, shapeId_);
    }
}

void SetUpAxisCommand::undo() {
    if (ProjectShape* p = DocumentEditor::shape(doc_, shapeId_)) {
        p->shape->annotations.up = old_;
        DocumentEditor::edited(doc_, shapeId_);
    }
}

// ---- PaintFacesCommand

PaintFacesCommand::PaintFacesCommand(ProjectDocument* doc, const QString& shapeId, const QVector<int>& faces, int segment)
    : doc_(doc), shapeId_(shapeId), segment_(segment) {
    if (const ProjectShape* p = doc->findShape(shapeId)) {
        const zm::Shape& s = *p->shape;
        wasEdited_ = p->segmentationEdited;
        for (int f : faces) {
            if (f < 0 || f >= s.mesh.faceCount()) continue;
            const int before = s.segmented() ? s.faceSegments[static_cast<std::size_t>(f)] : -1;
            if (before != segment) oldSegments_.emplace(f, before);
        }
        createdSegment_ = !s.annotations.segments.count(segment);
    }
    const int n = static_cast<int>(oldSegments_.size());
    const QString name = shapeName(doc, shapeId);
    setText(n == 1 ? tr("Paint 1 face of %1 into segment %2").arg(name).arg(segment)
                   : tr("Paint %1 faces of %2 into segment %3").arg(n).arg(name).arg(segment));
}

void PaintFacesCommand::redo() {
    ProjectShape* p = DocumentEditor::shape(doc_, shapeId_);
    if (!p) return;
    zm::Shape& s = *p->shape;
    if (!s.segmented()) s.faceSegments.assign(static_cast<std::size_t>(s.mesh.faceCount()), 0);
    for (const auto& [f, before] : oldSegments_) s.faceSegments[static_cast<std::size_t>(f)] = segment_;
    if (createdSegment_) s.annotations.segments[segment_] = SegmentInfo{};
    p->segmentationEdited = true;
    DocumentEditor::segmentationEdited(doc_, shapeId_);
}

void PaintFacesCommand::undo() {
    ProjectShape* p = DocumentEditor::shape(doc_, shapeId_);
    if (!p) return;
    zm::Shape& s = *p->shape;
    bool anyUnsegmented = false;
    for (const auto& [f, before] : oldSegments_) {
        s.faceSegments[static_cast<std::size_t>(f)] = before < 0 ? 0 : before;
        anyUnsegmented = anyUnsegmented || before < 0;
    }
    if (anyUnsegmented) s.faceSegments.clear();  // it was unsegmented before the first stroke
    if (createdSegment_) s.annotations.segments.erase(segment_);
    p->segmentationEdited = wasEdited_;
    DocumentEditor::segmentationEdited(doc_, shapeId_);
}

// ---- SetResultCommand

SetResultCommand::SetResultCommand(ProjectDocument* doc, std::shared_ptr<const DesignResult> result)
    : doc_(doc), old_(doc->resultPointer()), new_(std::move(result)) {
    if (new_)
        setText(new_->origin == QLatin1String("refine")    ? tr("Refine %1 + %2 from a search node").arg(new_->baseName, new_->animalName)
                : new_->origin == QLatin1String("control") ? tr("Merge the controlled base shape of %1 + %2").arg(new_->baseName, new_->animalName)
                : new_->origin == QLatin1String("pose")    ? tr("Refine %1 + %2 from the pose").arg(new_->baseName, new_->animalName)
                                                           : tr("Design %1 + %2").arg(new_->baseName, new_->animalName));
    else
        setText(tr("Remove the design result"));
}

void SetResultCommand::redo() { DocumentEditor::setResult(doc_, new_); }

void SetResultCommand::undo() { DocumentEditor::setResult(doc_, old_); }

// ---- SetDesignSetupCommand

SetDesignSetupCommand::SetDesignSetupCommand(ProjectDocument* doc, DesignSetup setup, const QString& text)
    : doc_(doc), old_(doc->designSetup()), new_(std::move(setup)) {
    setText(text);
}

void SetDesignSetupCommand::redo() { DocumentEditor::setSetup(doc_, new_); }

void SetDesignSetupCommand::undo() { DocumentEditor::setSetup(doc_, old_); }

// ---- PaintSalienceCommand

PaintSalienceCommand::PaintSalienceCommand(ProjectDocument* doc, const QString& shapeId, const QVector<int>& faces, bool salient)
    : doc_(doc), shapeId_(shapeId) {
    if (const zm::Shape* s = doc->shape(shapeId)) {
        for (int f : faces) {
            if (f < 0 || f >= s->mesh.faceCount() || s->faceSalient(f) == salient || before_.count(f)) continue;
            const auto it = s->annotations.faceOverrides.find(f);
            std::optional<FaceOverride> old;
            if (it != s->annotations.faceOverrides.end()) old = it->second;
            FaceOverride now = old.value_or(FaceOverride{});
            // Salience of the face's segment (what it shows without an override).
            bool segmentSalient = false;
            if (f < static_cast<int>(s->faceSegments.size()))
                if (auto seg = s->annotations.segments.find(s->faceSegments[static_cast<std::size_t>(f)]);
                    seg != s->annotations.segments.end())
                    segmentSalient = seg->second.salient;
            if (segmentSalient == salient) now.salient.reset();
            else now.salient = salient;
            before_.emplace(f, old);
            after_.emplace(f, now.vdr || now.salient ? std::optional<FaceOverride>(now) : std::nullopt);
        }
    }
    const int n = changes();
    const QString name = shapeName(doc, shapeId);
    if (salient) setText(n == 1 ? tr("Paint 1 face of %1 salient").arg(name) : tr("Paint %1 faces of %2 salient").arg(n).arg(name));
    else setText(n == 1 ? tr("Paint 1 face of %1 not salient").arg(name) : tr("Paint %1 faces of %2 not salient").arg(n).arg(name));
}

void PaintSalienceCommand::apply(bool forward) {
    ProjectShape* p = DocumentEditor::shape(doc_, shapeId_);
    if (!p) return;
    auto& overrides = p->shape->annotations.faceOverrides;
    for (const auto& [f, o] : forward ? after_ : before_) {
        if (o) overrides[f] = *o;
        else overrides.erase(f);
    }
    DocumentEditor::edited(doc_, shapeId_);
}

void PaintSalienceCommand::redo() { apply(true); }

void PaintSalienceCommand::undo() { apply(false); }

// ---- AcceptSuggestionCommand

AcceptSuggestionCommand::AcceptSuggestionCommand(ProjectDocument* doc, const QString& shapeId,
                                                 std::shared_ptr<const AnnotationSuggestion> suggestion, bool accept,
                                                 QUndoCommand* parent)
    : QUndoCommand(parent), doc_(doc), shapeId_(shapeId), suggestion_(std::move(suggestion)), accept_(accept) {
    if (const ProjectShape* p = doc->findShape(shapeId)) {
        oldSegments_ = p->shape->faceSegments;
        oldAnnotations_ = p->shape->annotations;
        oldEdited_ = p->segmentationEdited;
        oldDeformerEdited_ = p->deformerEdited;
    }
    const QString name = shapeName(doc, shapeId);
    setText(accept ? tr("Accept the suggested annotation of %1").arg(name) : tr("Discard the suggested annotation of %1").arg(name));
}

void AcceptSuggestionCommand::redo() {
    ProjectShape* p = DocumentEditor::shape(doc_, shapeId_);
    if (!p || !suggestion_) return;
    if (accept_) {
        p->shape->faceSegments = suggestion_->faceSegments;
        p->shape->annotations = suggestion_->annotations;
        // The project file must keep the suggested segmentation and rig: the mesh file has none.
        p->segmentationEdited = true;
        p->deformerEdited = suggestion_->annotations.hasDeformer();
    }
    DocumentEditor::setSuggestion(doc_, shapeId_, nullptr);
    if (accept_) DocumentEditor::segmentationEdited(doc_, shapeId_);
}

void AcceptSuggestionCommand::undo() {
    ProjectShape* p = DocumentEditor::shape(doc_, shapeId_);
    if (!p) return;
    if (accept_) {
        p->shape->faceSegments = oldSegments_;
        p->shape->annotations = oldAnnotations_;
        p->segmentationEdited = oldEdited_;
        p->deformerEdited = oldDeformerEdited_;
    }
    DocumentEditor::setSuggestion(doc_, shapeId_, suggestion_);
    if (accept_) DocumentEditor::segmentationEdited(doc_, shapeId_);
}

}  // namespace zm::doc
