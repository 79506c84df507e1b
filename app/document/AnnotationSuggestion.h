#pragma once
// A suggested annotation of one shape of the project (issue 16): what the engine's automatic
// annotation (annotate/AutoAnnotate.h) proposes — segmentation, segment names, VDR labels
// transferred from labelled bases, salience, the up axis, for animals a skeleton with
// skinning weights — kept beside the shape until the user accepts it (one undoable step
// that replaces the shape's segmentation and annotations) or discards it.
//
// A suggestion is a proposal, not an edit: receiving one changes no shape and pushes no
// command. It is saved with the project (ProjectShape::suggestion, `shapes[].suggestion` of
// the project file) and comes back, still a suggestion, when the project is opened; its
// arrival marks the project modified, so that closing asks before it is lost.
#include "shape/Shape.h"

#include <QString>
#include <QStringList>

#include <map>
#include <vector>

namespace zm::doc {

struct AnnotationSuggestion {
    std::vector<int> faceSegments;    ///< per face of the shape's mesh
    zm::ShapeAnnotations annotations; ///< role, up, segments, face overrides, deformer
    bool upEstimated = false;
    double upConfidence = 1.0;        ///< of the estimated up (UprightEstimate.h)
    QString namingMethod;             ///< "skeleton", "position" or empty
    int labelReferences = 0;          ///< labelled bases the VDR labels came from
    QStringList salient;              ///< names of the segments suggested salient
    bool salientByMeshSaliency = false;  ///< chosen by mesh saliency (no head found)
    std::map<int, double> saliency;   ///< animals: mean mesh saliency per segment (Lee et al. 2005), 0..1
    bool rigged = false;              ///< a skeleton with bone-heat weights was made
    QStringList messages;             ///< the annotation's remarks (uncertain up, rig skipped ...)
    double seconds = 0;
};

}  // namespace zm::doc
