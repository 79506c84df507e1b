#include "document/ProjectDocument.h"

#include "document/Commands.h"
#include "document/DesignTerms.h"

#include <QFileInfo>
#include <QSet>
#include <QUndoStack>

#include "pluginhost/TermParameters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace zm::doc {

namespace {
QString segmentLabel(const zm::Shape& s, int segment) {
    auto it = s.annotations.segments.find(segment);
    const QString name = it != s.annotations.segments.end() ? QString::fromStdString(it->second.name) : QString();
    return name.isEmpty() ? ProjectDocument::tr("segment %1").arg(segment) : name;
}

QString distanceText(double d) {
    return std::isinf(d) ? QStringLiteral("∞") : QString::number(d, 'g', 4);
}
}  // namespace

ProjectDocument::ProjectDocument(QObject* parent) : QObject(parent), undo_(new QUndoStack(this)) {
    connect(undo_, &QUndoStack::cleanChanged, this, &ProjectDocument::updateModified);
    connect(undo_, &QUndoStack::indexChanged, this, &ProjectDocument::updateModified);
}

ProjectDocument::~ProjectDocument() {
    // Commands refer to the document: delete them while it is still whole.
    undo_->clear();
}

const ProjectShape* ProjectDocument::findShape(const QString& id) const {
    if (id.isEmpty()) return nullptr;
    for (const ProjectShape& s : contents_.shapes)
        if (s.id == id) return &s;
    return nullptr;
}

ProjectShape* ProjectDocument::findMutable(const QString& id) { return const_cast<ProjectShape*>(findShape(id)); }

const zm::Shape* ProjectDocument::shape(const QString& id) const {
    const ProjectShape* s = findShape(id);
    return s ? s->shape.get() : nullptr;
}

QString ProjectDocument::idForSource(const ShapeSource& source) const {
    for (const ProjectShape& s : contents_.shapes)
        if (s.source == source) return s.id;
    return {};
}

double ProjectDocument::weight(const QString& term) const { return contents_.weights.value(term, kDefaultWeight); }

QMap<QString, double> ProjectDocument::weights() const {
    QMap<QString, double> w = contents_.weights;
    for (const DesignTerm& t : designTerms())
        if (!w.contains(t.id)) w.insert(t.id, kDefaultWeight);
    return w;
}

bool ProjectDocument::termEnabled(const QString& term) const {
    if (auto it = contents_.termsEnabled.find(term); it != contents_.termsEnabled.end()) return *it;
    const QList<DesignTerm> terms = designTerms();
    const DesignTerm* t = findTerm(terms, term);
    return t && t->defaultOn;
}

TermsEnabled ProjectDocument::termsEnabled() const {
    TermsEnabled on = contents_.termsEnabled;
    for (const DesignTerm& t : designTerms())
        if (!on.contains(t.id)) on.insert(t.id, t.defaultOn);
    return on;
}

double ProjectDocument::termParameter(const QString& term, const QString& name) const {
    if (auto it = contents_.termParameters.find(term); it != contents_.termParameters.end())
        if (auto p = it->find(name); p != it->end()) return *p;
    const QList<DesignTerm> terms = designTerms();
    if (const DesignTerm* t = findTerm(terms, term))
        if (const sdk::ParameterSpec* spec = findParameter(*t, name)) return spec->defaultValue;
    return std::numeric_limits<double>::quiet_NaN();
}

QStringList ProjectDocument::termIds() const {
    QSet<QString> ids;
    for (auto it = contents_.weights.cbegin(); it != contents_.weights.cend(); ++it) ids.insert(it.key());
    for (auto it = contents_.termsEnabled.cbegin(); it != contents_.termsEnabled.cend(); ++it) ids.insert(it.key());
    for (auto it = contents_.termParameters.cbegin(); it != contents_.termParameters.cend(); ++it) ids.insert(it.key());
    QStringList out(ids.begin(), ids.end());
    out.sort();
    return out;
}

std::vector<std::string> ProjectDocument::enabledTermIds() const {
    std::vector<std::string> ids;
    for (const DesignTerm& t : designTerms())
        if (termEnabled(t.id)) ids.push_back(t.id.toStdString());
    return ids;
}

std::map<std::string, std::map<std::string, double>> ProjectDocument::runParameters(const std::vector<std::string>& ids) const {
    std::map<std::string, std::map<std::string, double>> out;
    const QList<DesignTerm> terms = designTerms();
    for (const std::string& id : ids) {
        const QString term = QString::fromStdString(id);
        const DesignTerm* t = findTerm(terms, term);
        const auto values = contents_.termParameters.find(term);
        if (!t || values == contents_.termParameters.end()) continue;
        // A name the loaded term does not declare (a newer or older plugin's) stays in the
        // document and the file, but a run would refuse it.
        for (auto it = values->cbegin(); it != values->cend(); ++it)
            if (findParameter(*t, it.key())) out[id][it.key().toStdString()] = it.value();
    }
    return out;
}

ProjectContents ProjectDocument::contents() const {
    ProjectContents c = contents_;
    // Deep copies: the caller may keep them while the document goes on changing.
    for (ProjectShape& s : c.shapes) {
        s.shape = std::make_shared<zm::Shape>(*s.shape);
        s.suggestion = suggestions_.value(s.id);  // immutable: shared, not copied
    }
    c.weights = weights();
    c.termsEnabled = termsEnabled();  // the file records the enabled set exactly
    return c;
}

QString ProjectDocument::displayName() const {
    return filePath_.isEmpty() ? tr("Untitled") : QFileInfo(filePath_).fileName();
}

bool ProjectDocument::isModified() const { return recovered_ || unsavedSuggestion_ || !undo_->isClean(); }

void ProjectDocument::updateModified() {
    const bool m = isModified();
    if (m == lastModified_) return;
    lastModified_ = m;
    emit modifiedChanged(m);
}

QString ProjectDocument::nextId() {
    QSet<QString> used;
    for (const ProjectShape& s : contents_.shapes) used.insert(s.id);
    QString id;
    do id = QStringLiteral("s%1").arg(++idCounter_);
    while (used.contains(id));
    return id;
}

// ---- edits

QString ProjectDocument::addShape(const ShapeSource& source, zm::Shape shape) {
    ProjectShape p{nextId(), source, std::make_shared<zm::Shape>(std::move(shape)), false, false, {}};
    const QString id = p.id;
    undo_->push(new AddShapeCommand(this, std::move(p)));
    return id;
}

QString ProjectDocument::openShape(const ShapeSource& source, zm::Shape shape, OpenAs as) {
    const bool animal = as == OpenAs::ByRole ? shape.annotations.role == ShapeRole::Animal : as == OpenAs::Animal;
    const ShapeRoleSlot slot = animal ? ShapeRoleSlot::Animal : ShapeRoleSlot::Base;
    const QString name = QString::fromStdString(shape.name);
    QString id = idForSource(source);
    const QString current = slot == ShapeRoleSlot::Base ? baseId() : animalId();
    if (!id.isEmpty() && id == current) return id;
    auto* macro = new QUndoCommand(slot == ShapeRoleSlot::Base ? tr("Choose %1 as the base").arg(name)
                                                                : tr("Choose %1 as the animal").arg(name));
    if (id.isEmpty()) {
        id = nextId();
        new AddShapeCommand(this, ProjectShape{id, source, std::make_shared<zm::Shape>(std::move(shape)), false, false, {}}, macro);
    }
    // The selection command reads the old id now, the new shape's name at redo time.
    new SelectShapeCommand(this, slot, id, macro);
    undo_->push(macro);
    return id;
}

bool ProjectDocument::removeShape(const QString& id) {
    if (!findShape(id)) return false;
    undo_->push(new RemoveShapeCommand(this, id));
    return true;
}

bool ProjectDocument::setBase(const QString& id) {
    if ((!id.isEmpty() && !findShape(id)) || id == contents_.baseId) return false;
    undo_->push(new SelectShapeCommand(this, ShapeRoleSlot::Base, id));
    return true;
}

bool ProjectDocument::setAnimal(const QString& id) {
    if ((!id.isEmpty() && !findShape(id)) || id == contents_.animalId) return false;
    undo_->push(new SelectShapeCommand(this, ShapeRoleSlot::Animal, id));
    return true;
}

bool ProjectDocument::setWeight(const QString& term, double value, bool mergeWithPrevious) {
    if (term.isEmpty() || !std::isfinite(value) || value < 0 || value > kMaxWeight) return false;
    const double old = weight(term);
    if (old == value) return false;
    undo_->push(new SetWeightCommand(this, term, old, value, mergeWithPrevious));
    return true;
}

bool ProjectDocument::setTermEnabled(const QString& term, bool enabled) {
    if (term.isEmpty() || termEnabled(term) == enabled) return false;
    const auto it = contents_.termsEnabled.find(term);
    const std::optional<bool> old = it != contents_.termsEnabled.end() ? std::optional<bool>(*it) : std::nullopt;
    undo_->push(new SetTermEnabledCommand(this, term, old, enabled));
    return true;
}

bool ProjectDocument::setTermParameter(const QString& term, const QString& name, double value, bool mergeWithPrevious) {
    const QList<DesignTerm> terms = designTerms();
    const DesignTerm* t = findTerm(terms, term);
    const sdk::ParameterSpec* spec = t ? findParameter(*t, name) : nullptr;
    if (!spec) return false;
    try {
        checkParameterValue(*spec, value, (term + QLatin1Char('.') + name).toStdString());
    } catch (const std::exception&) {
        return false;
    }
    if (termParameter(term, name) == value) return false;
    std::optional<double> old;
    if (auto it = contents_.termParameters.find(term); it != contents_.termParameters.end())
        if (auto p = it->find(name); p != it->end()) old = *p;
    undo_->push(new SetTermParameterCommand(this, term, name, old, value, mergeWithPrevious));
    return true;
}

std::vector<int> ProjectDocument::baseSegmentRemovals(const QString& baseId) const {
    const zm::Shape* base = shape(baseId);
    const std::vector<int> ids = base ? base->segmentIds() : std::vector<int>{};
    std::vector<int> out;
    for (int s : contents_.run.removeBaseSegments)
        if (!base || std::find(ids.begin(), ids.end(), s) != ids.end()) out.push_back(s);
    return out;
}

bool ProjectDocument::pushRunSettings(RunSetting which, const RunSettings& next, bool mergeWithPrevious) {
    if (next == contents_.run) return false;
    undo_->push(new SetRunSettingCommand(this, which, contents_.run, next, mergeWithPrevious));
    return true;
}

bool ProjectDocument::setProxyFaces(int faces, bool mergeWithPrevious) {
    if (faces < RunSettings::kMinProxyFaces || faces > RunSettings::kMaxProxyFaces) return false;
    RunSettings r = contents_.run;
    r.proxyFaces = faces;
    return pushRunSettings(RunSetting::ProxyFaces, r, mergeWithPrevious);
}

bool ProjectDocument::setGenerations(int generations, bool mergeWithPrevious) {
    if (generations < 0 || generations > RunSettings::kMaxGenerations) return false;
    RunSettings r = contents_.run;
    r.generations = generations;
    return pushRunSettings(RunSetting::Generations, r, mergeWithPrevious);
}

bool ProjectDocument::setSeed(int seed, bool mergeWithPrevious) {
    if (seed < 0 || seed > RunSettings::kMaxSeed) return false;
    RunSettings r = contents_.run;
    r.seed = seed;
    return pushRunSettings(RunSetting::Seed, r, mergeWithPrevious);
}

bool ProjectDocument::setPlacementsCompete(bool compete) {
    RunSettings r = contents_.run;
    r.placementsCompete = compete;
    return pushRunSettings(RunSetting::PlacementsCompete, r, false);
}

bool ProjectDocument::setLimbAlignment(const QString& mode) {
    if (!RunSettings::isLimbAlignment(mode)) return false;
    RunSettings r = contents_.run;
    r.limbAlignment = mode;
    return pushRunSettings(RunSetting::LimbAlignment, r, false);
}

bool ProjectDocument::setAutomaticRemovals(bool on) {
    RunSettings r = contents_.run;
    r.automaticRemovals = on;
    return pushRunSettings(RunSetting::AutomaticRemovals, r, false);
}

bool ProjectDocument::setBaseSegmentRemoved(int segment, bool removed) {
    RunSettings r = contents_.run;
    QList<int>& list = r.removeBaseSegments;
    if (removed == list.contains(segment)) return false;
    if (removed) {
        list.append(segment);
        std::sort(list.begin(), list.end());
    } else {
        list.removeAll(segment);
    }
    return pushRunSettings(RunSetting::RemoveBaseSegments, r, false);
}

bool ProjectDocument::setSegmentName(const QString& id, int segment, const QString& name) {
    const zm::Shape* s = shape(id);
    if (!s) return false;
    SegmentInfo info;
    if (auto it = s->annotations.segments.find(segment); it != s->annotations.segments.end()) info = it->second;
    if (QString::fromStdString(info.name) == name) return false;
    const QString old = segmentLabel(*s, segment);
    info.name = name.toStdString();
    undo_->push(new SetSegmentCommand(this, id, segment, info,
                                      tr("Rename %1 of %2 to \"%3\"").arg(old, QString::fromStdString(s->name), name)));
    return true;
}

bool ProjectDocument::setSegmentVdr(const QString& id, int segment, const VdrLabel& label) {
    const zm::Shape* s = shape(id);
    if (!s || std::isnan(label.distance) || label.distance < 0) return false;
    SegmentInfo info;
    if (auto it = s->annotations.segments.find(segment); it != s->annotations.segments.end()) info = it->second;
    if (info.vdr == label) return false;
    info.vdr = label;
    const QString zone = label.zone == VdrLabel::Zone::Restricted ? tr("restricted") : tr("free");
    undo_->push(new SetSegmentCommand(this, id, segment, info,
                                      tr("Set %1 of %2 to %3, distance %4")
                                          .arg(segmentLabel(*s, segment), QString::fromStdString(s->name), zone,
                                               distanceText(label.distance))));
    return true;
}

bool ProjectDocument::setSegmentSalient(const QString& id, int segment, bool salient) {
    const zm::Shape* s = shape(id);
    if (!s) return false;
    SegmentInfo info;
    if (auto it = s->annotations.segments.find(segment); it != s->annotations.segments.end()) info = it->second;
    if (info.salient == salient) return false;
    info.salient = salient;
    const QString text = salient ? tr("Mark %1 of %2 salient") : tr("Mark %1 of %2 not salient");
    undo_->push(new SetSegmentCommand(this, id, segment, info,
                                      text.arg(segmentLabel(*s, segment), QString::fromStdString(s->name))));
    return true;
}

bool ProjectDocument::setUpAxis(const QString& id, const UpAxis& up) {
    const zm::Shape* s = shape(id);
    if (!s || s->annotations.up == up || up.axis < 0 || up.axis > 2 || (up.sign != 1 && up.sign != -1)) return false;
    undo_->push(new SetUpAxisCommand(this, id, up));
    return true;
}

bool ProjectDocument::paintFaces(const QString& id, const QVector<int>& faces, int segment) {
    const zm::Shape* s = shape(id);
    if (!s || segment < 0) return false;
    bool change = false;
    for (int f : faces) {
        if (f < 0 || f >= s->mesh.faceCount()) continue;
        if (!s->segmented() || s->faceSegments[static_cast<std::size_t>(f)] != segment) change = true;
    }
    if (!change) return false;
    undo_->push(new PaintFacesCommand(this, id, faces, segment));
    return true;
}

bool ProjectDocument::setResult(std::shared_ptr<const DesignResult> result) {
    if (result == contents_.result) return false;
    undo_->push(new SetResultCommand(this, std::move(result)));
    return true;
}

bool ProjectDocument::setDesignSetup(const DesignSetup& setup, const QString& text) {
    if (setup == contents_.setup) return false;
    undo_->push(new SetDesignSetupCommand(this, setup, text));
    return true;
}

// ---- suggested annotations

const AnnotationSuggestion* ProjectDocument::suggestion(const QString& id) const {
    auto it = suggestions_.find(id);
    return it != suggestions_.end() && findShape(id) ? it->get() : nullptr;
}

bool ProjectDocument::setSuggestion(const QString& id, AnnotationSuggestion s) {
    const zm::Shape* shape = this->shape(id);
    if (!shape || s.faceSegments.size() != static_cast<std::size_t>(shape->mesh.faceCount())) return false;
    suggestions_[id] = std::make_shared<const AnnotationSuggestion>(std::move(s));
    unsavedSuggestion_ = true;  // it is saved with the project: closing must ask
    emit suggestionChanged(id);
    updateModified();
    return true;
}

bool ProjectDocument::acceptSuggestion(const QString& id) {
    const AnnotationSuggestion* s = suggestion(id);
    if (!s) return false;
    const QString name = QString::fromStdString(shape(id)->name);
    auto* macro = new QUndoCommand(tr("Accept the suggested annotation of %1").arg(name));
    new AcceptSuggestionCommand(this, id, suggestions_.value(id), true, macro);
    // A shape suggested as the other role moves to that slot (and leaves its old one).
    const bool animal = s->annotations.role == ShapeRole::Animal;
    if (animal && animalId() != id) {
        if (baseId() == id) new SelectShapeCommand(this, ShapeRoleSlot::Base, QString(), macro);
        new SelectShapeCommand(this, ShapeRoleSlot::Animal, id, macro);
    } else if (!animal && baseId() != id) {
        if (animalId() == id) new SelectShapeCommand(this, ShapeRoleSlot::Animal, QString(), macro);
        new SelectShapeCommand(this, ShapeRoleSlot::Base, id, macro);
    }
    undo_->push(macro);
    return true;
}

bool ProjectDocument::discardSuggestion(const QString& id) {
    if (!suggestion(id)) return false;
    undo_->push(new AcceptSuggestionCommand(this, id, suggestions_.value(id), false));
    return true;
}

// ---- whole document

void ProjectDocument::clear() { setContents(ProjectContents{}, QString()); }

void ProjectDocument::setContents(ProjectContents contents, const QString& filePath) {
    undo_->clear();
    contents_ = std::move(contents);
    suggestions_.clear();
    unsavedSuggestion_ = false;
    // Saved suggestions go back beside their shapes (a suggestion that does not fit its
    // mesh any more is dropped: parseProject already reported it).
    for (ProjectShape& s : contents_.shapes) {
        if (s.suggestion && s.shape && s.suggestion->faceSegments.size() == static_cast<std::size_t>(s.shape->mesh.faceCount()))
            suggestions_[s.id] = s.suggestion;
        s.suggestion.reset();
    }
    idCounter_ = 0;
    for (const ProjectShape& s : contents_.shapes) {
        bool ok = false;
        const int n = s.id.mid(1).toInt(&ok);
        if (ok) idCounter_ = std::max(idCounter_, n);
    }
    recovered_ = false;
    const bool pathChanged = filePath_ != filePath;
    filePath_ = filePath;
    undo_->setClean();
    emit contentsReset();
    emit shapesChanged();
    emit baseChanged(contents_.baseId);
    emit animalChanged(contents_.animalId);
    emit resultChanged();
    emit designSetupChanged();
    for (auto it = contents_.weights.cbegin(); it != contents_.weights.cend(); ++it) emit weightChanged(it.key(), it.value());
    for (auto it = contents_.termsEnabled.cbegin(); it != contents_.termsEnabled.cend(); ++it)
        emit termEnabledChanged(it.key(), it.value());
    for (auto it = contents_.termParameters.cbegin(); it != contents_.termParameters.cend(); ++it)
        for (auto p = it->cbegin(); p != it->cend(); ++p) emit termParameterChanged(it.key(), p.key());
    for (RunSetting r : {RunSetting::ProxyFaces, RunSetting::Generations, RunSetting::Seed, RunSetting::PlacementsCompete,
                         RunSetting::LimbAlignment, RunSetting::AutomaticRemovals, RunSetting::RemoveBaseSegments})
        emit runSettingChanged(r);
    if (pathChanged) emit filePathChanged(filePath_);
    for (auto it = suggestions_.cbegin(); it != suggestions_.cend(); ++it) emit suggestionChanged(it.key());
    updateModified();
}

void ProjectDocument::markSaved(const QString& filePath) {
    recovered_ = false;
    unsavedSuggestion_ = false;
    const bool changed = filePath_ != filePath;
    filePath_ = filePath;
    undo_->setClean();
    if (changed) emit filePathChanged(filePath_);
    updateModified();
}

void ProjectDocument::markRecovered() {
    recovered_ = true;
    updateModified();
}

}  // namespace zm::doc
