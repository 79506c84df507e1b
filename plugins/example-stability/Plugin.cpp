#include "StabilityTerm.h"

#include <zoomorph/sdk/Plugin.h>

ZOOMORPH_PLUGIN(registrar->addEnergyTerm([] { return std::make_unique<zm::example::StabilityTerm>(); });)
