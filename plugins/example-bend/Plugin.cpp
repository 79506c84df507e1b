// Entry points of the example "bend" deformer plugin.
#include "BendDeformer.h"

#include <zoomorph/sdk/Plugin.h>

#include <memory>

ZOOMORPH_PLUGIN(registrar->addAnimalDeformer([] { return std::make_unique<zm::example::BendDeformer>(); });)
