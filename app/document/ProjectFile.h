#pragma once
// Project files (.zoomorph): one JSON document, format described in README.md here.
//
// Saving is atomic (zm::writeFileAtomically): a crash leaves the old file or the new one.
// Loading is all-or-nothing: the file is parsed and every shape resolved (regenerated from
// the default library or re-read from its mesh file, then the saved annotations applied)
// before anything is returned, so a corrupt file, a newer format version or a missing
// mesh leaves the caller's document untouched. Errors are zm::InputError (content) or
// zm::IoError (file system), each one line naming the file and, for content errors, the
// JSON path ("p.zoomorph: shapes[1].segments[0].distance: expected a number or \"inf\"").
//
// One exception to all-or-nothing: the energy-term settings (design.weights, design.terms)
// and the run settings (design.proxyFaces, generations, seed, placementsCompete, limbAlignment,
// automaticRemovals, removeBaseSegments: RunSettings.h) are read leniently. A missing key
// keeps its default; a damaged entry (a wrong type, a weight outside [0, 10], a seed
// that is no integer) is left at its default and reported in `warnings`, one line naming
// the file and the JSON path, and the rest of the project opens: a bad slider value must
// not cost the shapes, their annotations or the result. What the loaded plugins make of the settings (a term
// none provides, a parameter value outside its declaration) is checked afterwards by
// checkTermSettings (TermSettingsCheck.h), which knows the plugins.
#include "document/ProjectDocument.h"

#include <QByteArray>
#include <QDateTime>
#include <QString>
#include <QStringList>

#include <functional>

namespace zm::doc {

inline constexpr int kProjectFormatVersion = 1;
inline constexpr const char* kProjectFormatName = "zoomorph-project";
inline constexpr const char* kProjectExtension = "zoomorph";

/// Recovery information stored by autosave (the "x-recovery" object).
struct RecoveryInfo {
    QString originalPath;  ///< the project's own file, empty for an untitled project
    QDateTime savedAt;
};

/// Produces the shape a source refers to (before the saved annotations are applied).
/// Throws zm::Error on failure. The default resolves library names with
/// makeDefaultShape and files with loadShape.
using ShapeResolver = std::function<zm::Shape(const ShapeSource&)>;
ShapeResolver defaultShapeResolver();

/// The JSON text of a project. `projectPath` (may be empty) is used to store mesh file
/// paths relative to the project as well as absolute.
QByteArray serializeProject(const ProjectContents& contents, const QString& projectPath,
                            const RecoveryInfo* recovery = nullptr);

/// Parses and resolves a project. `projectPath` names the file in messages and anchors
/// relative mesh paths. Throws InputError / IoError. Problems of the term settings that
/// were ignored are appended to `warnings` (when given).
ProjectContents parseProject(const QByteArray& json, const QString& projectPath, const ShapeResolver& resolver,
                             RecoveryInfo* recovery = nullptr, QStringList* warnings = nullptr);

void saveProject(const ProjectContents& contents, const QString& path);
ProjectContents loadProject(const QString& path, const ShapeResolver& resolver = defaultShapeResolver(),
                            RecoveryInfo* recovery = nullptr, QStringList* warnings = nullptr);

}  // namespace zm::doc
