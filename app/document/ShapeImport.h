#pragma once
// Importing a mesh file as a shape (run it on a worker thread: assimp and big meshes can
// take a while). Never throws: failures come back as a message naming the file.
//
// A mesh without an annotations sidecar (NAME.shape.json) is imported as it is — without a
// segmentation it gets one segment (0, "whole") so that labels can be set and faces
// painted — and `needsAnnotation` says so: the studio then runs the automatic annotation
// (AnnotationJob.h) and shows its result as a suggestion. Its role, category and up axis
// come from a manifest.csv beside the mesh when that lists it (the benchmark folders,
// catalog/Manifest.h), else the role is base.
#include "shape/Shape.h"

#include <QString>
#include <QStringList>

#include <optional>

namespace zm::doc {

struct ImportResult {
    bool ok = false;
    QString path;
    QString error;         ///< one line, "FILE: problem"
    QStringList warnings;  ///< consistency warnings, repairs, annotation defaults
    bool needsAnnotation = false;  ///< no NAME.shape.json: suggest an annotation
    bool hadSegmentation = false;  ///< a segmentation sidecar (NAME.seg, NAME_0.seg) was read
    std::optional<zm::UpAxis> knownUp;  ///< the manifest's up axis (else it is estimated)
    zm::Shape shape;
};

ImportResult importShapeFile(const QString& path);

/// The file-dialog filter for meshes the engine reads ("Meshes (*.off *.obj ...)").
QString meshFileFilter();

}  // namespace zm::doc
