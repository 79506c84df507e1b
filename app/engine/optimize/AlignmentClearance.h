#pragma once
// A local transform that respects the base's design restriction (issue 14).
//
// The paper's local transforms align a_i onto b_i by their shapes alone (non-rigid ICP).
// When b_i is thinner than a_i and carries a restricted side — a horse's torso onto a
// chair's seat, whose top is the Infinite Restricted sitting space — the aligned segment
// sits half above the seat: the VDR then cuts that half away and the cut is a visible gash
// along the whole body, so the correspondence that makes a horse chair (torso under the
// seat) scores worse than any that keeps the horse away from the chair. Here the aligned
// segment is moved, along one of the base's axes and by at most its own size, to where the
// fewest of its points lie in the restricted zone of the rest base (the smallest move that
// does so; moving is charged a little, so an already clear alignment stays put). It is
// the animal segment *meeting* the base part on its free side, as the Fig. 1 designs do.
#include "vdr/ZoneField.h"

#include <vector>

namespace zm {

struct ClearanceOptions {
    /// An alignment with at most this fraction of its points restricted is left as it is.
    double tolerated = 0.05;
    /// Cost of a move, per segment size, in units of the restricted fraction.
    double moveCost = 0.1;
    int steps = 4;  ///< moves of k/steps of the segment's size along ±x, ±y, ±z, k = 1..steps
};

/// The translation to add to the aligned points (zero when none is better).
Vec3 clearanceShift(const std::vector<Vec3>& aligned, const ZoneField& restZones, const ClearanceOptions& options = {});

}  // namespace zm
