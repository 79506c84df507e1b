#pragma once
// The annotation a batch makes for a shape that the library knows only from manifest.csv
// (docs/batch.md, "Shapes labelled by manifest.csv"). `zoomorph design` reads a mesh's
// annotations from its own sidecars; a mesh labelled by the manifest alone has none, so a
// fourleg the index lists as an animal would be designed as an unannotated base. Before its
// pairs run, the batch runs the engine's automatic annotation (annotate/AutoAnnotate.h, what
// `zoomorph annotate MESH --role R --category C --up AXIS --keep-segmentation` does) with the
// manifest's role, category and up axis, and passes the result to each design
// (--animal-seg/--animal-annotations, or --base-...).
//
// The files go to OUT/.annotations/KEY.{seg,shape.json} (+ KEY.tgf, KEY-weights.dmat for a
// rigged animal), each written atomically, and last KEY.stamp.json: the stamps (size,
// modification time) of the mesh and of its NAME.seg / NAME_0.seg, the labels and the
// algorithm version. A later run with equal stamps reuses the files; a changed mesh,
// segmentation or label makes them again. The library folder is never written to.
//
// Segmentation: the mesh's own NAME.seg (else NAME_0.seg, the benchmark's first annotator)
// when it has one — the segmentation the index scored it with — else the SDF segmentation.
// An animal that cannot be rigged (no deformer) is an error: its designs could not run.
#include "batch/BatchManifest.h"
#include "batch/BatchPair.h"

#include <string>

namespace zm {

/// Bumped when the annotation made here changes: earlier ones are made again.
inline constexpr int kAutoAnnotationVersion = 1;

/// OUT/.annotations
std::string autoAnnotationDir(const std::string& outDir);

/// True when the mesh file has no NAME.shape.json beside it (so that `zoomorph design`
/// would find no annotations of its own). Default-library names are never annotated.
bool needsAutoAnnotation(const std::string& meshPath);

struct AutoAnnotationResult {
    AnnotatedShape shape;           ///< for the manifest (paths relative to OUT)
    std::string annotationsPath;    ///< absolute: what the design gets
    std::string segmentationPath;   ///< absolute
    bool reused = false;            ///< an earlier run's files (stamps equal)
    bool ok() const { return shape.error.empty(); }
};

/// Makes (or reuses) the annotation of `meshPath` with `labels` into OUT/.annotations.
/// Never throws for a shape that cannot be annotated: shape.error says why, naming the file.
AutoAnnotationResult autoAnnotate(const std::string& outDir, const std::string& meshPath, const ManifestLabels& labels);

/// One line for the log: "381 (animal, fourleg, up +y): auto-annotated in 4.1 s, 6 segments
/// (its own 381_0.seg), rigged -> .annotations/381.shape.json", "... reused ...", or the error.
std::string autoAnnotationLine(const AutoAnnotationResult& r);

}  // namespace zm
