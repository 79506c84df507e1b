#include "StandingTerm.h"

#include <zoomorph/sdk/Plugin.h>

ZOOMORPH_PLUGIN(registrar->addEnergyTerm([] { return std::make_unique<zm::plugins::StandingTerm>(); });)
