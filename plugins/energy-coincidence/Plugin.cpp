#include "CoincidenceTerm.h"

#include <zoomorph/sdk/Plugin.h>

ZOOMORPH_PLUGIN(registrar->addEnergyTerm([] { return std::make_unique<zm::plugins::CoincidenceTerm>(); });)
