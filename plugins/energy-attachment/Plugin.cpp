#include "AttachmentTerm.h"

#include <zoomorph/sdk/Plugin.h>

ZOOMORPH_PLUGIN(registrar->addEnergyTerm([] { return std::make_unique<zm::plugins::AttachmentTerm>(); });)
