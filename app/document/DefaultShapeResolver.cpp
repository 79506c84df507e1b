// defaultShapeResolver (declared in ProjectFile.h). Kept out of ProjectFile.cpp so that the
// project-file parser (zm_projectfile) needs only QtCore and zm_shape: the default library
// pulls in the engine (annotation, proxies), which the fuzz target must not instrument.
#include "document/ProjectFile.h"

#include "library/DefaultLibrary.h"
#include "shape/ShapeIO.h"

namespace zm::doc {

ShapeResolver defaultShapeResolver() {
    return [](const ShapeSource& source) -> zm::Shape {
        if (source.isLibrary()) return makeDefaultShape(source.name.toStdString());
        return loadShape(source.path.toStdString()).shape;
    };
}

}  // namespace zm::doc
