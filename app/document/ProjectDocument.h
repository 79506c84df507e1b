#pragma once
// The project document: the shapes opened (from the default library or mesh files),
// which one is the base and which the animal, their editable annotations (segment
// names, VDR labels, salience, up axis, painted segmentation) and the design parameters
// (the energy terms a design uses, their weights of Eq. 2 and their parameter values:
// TermSettings.h; the run settings — proxy faces, generations, seed, placements compete,
// removals: RunSettings.h; the Design dock only shows and edits these).
//
// Every mutation goes through an undoable command on undoStack() (see Commands.h), with
// a readable text for the Undo History ("Set weight of Registration to 2.5"). Methods
// that replace the whole document (clear, setContents) are not undoable and clear the
// history. The document is modified when the undo stack is not at its clean index (or
// after a recovery, until saved).
//
// Thread: GUI thread only. Shapes are handed out as const pointers valid until the next
// mutation that removes them; copy what a background job needs.
#include "document/AnnotationSuggestion.h"
#include "document/DesignResult.h"
#include "document/DesignSetup.h"
#include "document/RunSettings.h"
#include "document/ShapeSource.h"
#include "document/TermSettings.h"

#include "shape/Shape.h"

#include <QMap>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QVector>

#include <map>
#include <memory>
#include <string>
#include <vector>

class QUndoStack;

namespace zm::doc {

/// One shape opened in the project.
struct ProjectShape {
    QString id;                         ///< "s1", "s2", ...: unique within the project
    ShapeSource source;
    std::shared_ptr<zm::Shape> shape;   ///< edited only through commands
    bool segmentationEdited = false;    ///< faces were painted: the project stores faceSegments
    /// The deformer (skeleton + weights, or an FFD lattice) came from an accepted suggestion,
    /// not from the mesh's sidecars: the project stores it.
    bool deformerEdited = false;
    /// A suggested annotation not yet accepted or discarded (AnnotationSuggestion.h): saved
    /// with the project so that an automatic annotation is not lost with the session.
    /// ProjectDocument keeps it beside the shape (suggestion()); only contents() and
    /// setContents() carry it here.
    std::shared_ptr<const AnnotationSuggestion> suggestion;
};

/// Everything a project file holds (and what setContents replaces the document with).
struct ProjectContents {
    std::vector<ProjectShape> shapes;
    QString baseId, animalId;
    QMap<QString, double> weights;  ///< term id -> weight; missing terms weigh kDefaultWeight
    TermsEnabled termsEnabled;      ///< missing terms: their default-on
    TermParameterValues termParameters;  ///< values changed from the declared defaults
    RunSettings run;                ///< proxy faces, generations, seed, removals (RunSettings.h)
    std::shared_ptr<const DesignResult> result;  ///< the last design run, or null
    DesignSetup setup;  ///< further animals and pinned handles (DesignSetup.h)
};

class ProjectDocument : public QObject {
    Q_OBJECT
public:
    explicit ProjectDocument(QObject* parent = nullptr);
    ~ProjectDocument() override;

    QUndoStack* undoStack() const { return undo_; }

    // ---- state
    const std::vector<ProjectShape>& shapes() const { return contents_.shapes; }
    const ProjectShape* findShape(const QString& id) const;
    /// The shape with this id, or nullptr.
    const zm::Shape* shape(const QString& id) const;
    /// Id of the first shape opened from `source`, or empty.
    QString idForSource(const ShapeSource& source) const;
    QString baseId() const { return contents_.baseId; }
    QString animalId() const { return contents_.animalId; }
    const zm::Shape* base() const { return shape(contents_.baseId); }
    const zm::Shape* animal() const { return shape(contents_.animalId); }
    double weight(const QString& term) const;
    /// All weights of the paper's terms (defaults filled in) plus any others set.
    QMap<QString, double> weights() const;
    /// The current design result, or nullptr.
    const DesignResult* result() const { return contents_.result.get(); }
    std::shared_ptr<const DesignResult> resultPointer() const { return contents_.result; }
    /// Further animals and pinned handles.
    const DesignSetup& designSetup() const { return contents_.setup; }
    /// Whether a design uses the term: as the designer set it, else the loaded term's
    /// default-on (false for a term no loaded plugin provides).
    bool termEnabled(const QString& term) const;
    /// termEnabled of every loaded term plus any others set.
    TermsEnabled termsEnabled() const;
    /// The value of a term's parameter: the designer's, else the declared default (NaN
    /// when neither the document nor a loaded term has it).
    double termParameter(const QString& term, const QString& name) const;
    /// The values the designer changed (any term, loaded or not).
    const TermParameterValues& termParameterValues() const { return contents_.termParameters; }
    /// Every term id the document holds a setting for (weights, on/off, parameters),
    /// sorted; with the loaded terms this tells which settings belong to no loaded plugin.
    QStringList termIds() const;
    /// The loaded terms a design uses, in term-list order (designTerms()).
    std::vector<std::string> enabledTermIds() const;
    /// The changed parameter values of `terms` that a loaded term declares (what a run
    /// is given; the rest stay the declared defaults).
    std::map<std::string, std::map<std::string, double>> runParameters(const std::vector<std::string>& terms) const;
    /// Proxy faces, generations, seed, placements compete, removals: what the next
    /// evaluation or design uses.
    const RunSettings& runSettings() const { return contents_.run; }
    /// The removals a run on shape `baseId` uses: the segments to remove that it has (all
    /// of them when no such shape is open), sorted.
    std::vector<int> baseSegmentRemovals(const QString& baseId) const;
    /// A copy of the whole state (what a project file stores).
    ProjectContents contents() const;

    QString filePath() const { return filePath_; }
    /// File name without folder, or "Untitled".
    QString displayName() const;
    bool isModified() const;

    // ---- edits: each pushes one undoable command; returns false (and pushes nothing)
    //      when the arguments name nothing or change nothing.
    /// Adds a shape; returns its new id.
    QString addShape(const ShapeSource& source, zm::Shape shape);
    enum class OpenAs { ByRole, Base, Animal };
    /// Adds the shape (unless already open from the same source) and makes it the base
    /// or the animal (by its role unless told), as one command. Returns the id.
    QString openShape(const ShapeSource& source, zm::Shape shape, OpenAs as = OpenAs::ByRole);
    bool removeShape(const QString& id);
    bool setBase(const QString& id);    ///< "" = none
    bool setAnimal(const QString& id);  ///< "" = none
    /// mergeWithPrevious: fold into the previous weight command of the same term (a
    /// slider drag is one undo step).
    /// The value must lie in [0, kMaxWeight].
    bool setWeight(const QString& term, double value, bool mergeWithPrevious = false);
    /// Uses the term in designs or not.
    bool setTermEnabled(const QString& term, bool enabled);
    /// Sets a parameter of a loaded term; false when the term or parameter is not loaded or
    /// the value is not valid for its declaration (range, integer, choice).
    /// mergeWithPrevious: fold into the previous command of the same parameter (one spin-box
    /// edit is one undo step).
    bool setTermParameter(const QString& term, const QString& name, double value, bool mergeWithPrevious = false);
    /// The run settings (RunSettings.h), one undoable command per change; false when the
    /// value is out of range or changes nothing. mergeWithPrevious: fold into the previous
    /// command of the same setting (a spin-box edit is one undo step).
    bool setProxyFaces(int faces, bool mergeWithPrevious = false);     ///< [kMinProxyFaces, kMaxProxyFaces]
    bool setGenerations(int generations, bool mergeWithPrevious = false);  ///< [0, kMaxGenerations]
    bool setSeed(int seed, bool mergeWithPrevious = false);            ///< [0, kMaxSeed]
    bool setPlacementsCompete(bool compete);
    bool setLimbAlignment(const QString& mode);  ///< "best", "on" or "off" (RunSettings::limbAlignment)
    bool setAutomaticRemovals(bool on);
    /// Adds the base segment to the segments the next merge removes, or takes it out.
    bool setBaseSegmentRemoved(int segment, bool removed);
    bool setSegmentName(const QString& id, int segment, const QString& name);
    bool setSegmentVdr(const QString& id, int segment, const VdrLabel& label);
    bool setSegmentSalient(const QString& id, int segment, bool salient);
    bool setUpAxis(const QString& id, const UpAxis& up);
    /// Assigns faces to a segment (brush painting); creates the segment (free, not
    /// salient) when it does not exist yet.
    bool paintFaces(const QString& id, const QVector<int>& faces, int segment);
    /// Replaces the design result (nullptr: removes it), as one undoable step.
    bool setResult(std::shared_ptr<const DesignResult> result);

    /// Replaces the design set-up as one undoable step named `text` (false: no change).
    bool setDesignSetup(const DesignSetup& setup, const QString& text);

    // ---- suggested annotations (AnnotationSuggestion.h)
    /// The pending suggestion for a shape, or nullptr.
    const AnnotationSuggestion* suggestion(const QString& id) const;
    /// Keeps `s` as the suggestion for shape `id` (replacing an earlier one). A proposal,
    /// not an edit: no command, the shape is unchanged. False when `id` names no shape or
    /// the suggestion does not fit its mesh (face count).
    bool setSuggestion(const QString& id, AnnotationSuggestion s);
    /// Replaces the shape's segmentation and annotations with its suggestion, as one
    /// undoable step (undo brings the suggestion back). When the suggested role differs,
    /// the shape also becomes the base or the animal accordingly, in the same step.
    bool acceptSuggestion(const QString& id);
    /// Drops the suggestion, as an undoable step.
    bool discardSuggestion(const QString& id);

    // ---- whole-document operations (not undoable, clear the history)
    void clear();
    void setContents(ProjectContents contents, const QString& filePath);
    /// After a successful save: sets the path and the clean state.
    void markSaved(const QString& filePath);
    /// After opening a recovery file: modified until saved.
    void markRecovered();

signals:
    void shapesChanged();                          ///< shapes added or removed
    void shapeEdited(const QString& id);           ///< annotations changed (labels, names, up axis)
    void segmentationEdited(const QString& id);    ///< faceSegments changed (painting)
    void baseChanged(const QString& id);
    void animalChanged(const QString& id);
    void weightChanged(const QString& term, double value);
    void termEnabledChanged(const QString& term, bool enabled);
    void termParameterChanged(const QString& term, const QString& name);
    void runSettingChanged(zm::doc::RunSetting setting);
    void filePathChanged(const QString& path);
    void modifiedChanged(bool modified);
    void resultChanged();                          ///< the design result was set, replaced or removed
    void designSetupChanged();                     ///< further animals or pins changed
    void contentsReset();                          ///< everything replaced (new / open)
    void suggestionChanged(const QString& id);     ///< a suggestion arrived, was accepted, discarded or restored

private:
    friend class DocumentEditor;  // the commands' access to the raw state (Commands.cpp)
    ProjectShape* findMutable(const QString& id);
    QString nextId();
    void updateModified();
    bool pushRunSettings(RunSetting which, const RunSettings& next, bool mergeWithPrevious);

    QUndoStack* undo_ = nullptr;
    ProjectContents contents_;
    QMap<QString, std::shared_ptr<const AnnotationSuggestion>> suggestions_;  ///< saved in project files (ProjectShape::suggestion)
    bool unsavedSuggestion_ = false;  ///< a suggestion arrived since the last save: the project is modified
    QString filePath_;
    int idCounter_ = 0;
    bool recovered_ = false;
    bool lastModified_ = false;
};

}  // namespace zm::doc

Q_DECLARE_METATYPE(zm::doc::RunSetting)
