#pragma once
// D_m (Eq. 3) shared by several correspondence searches of one design problem.
//
// The paper's D_m is "the median of the energies encountered during the correspondence
// search". When one design runs the search more than once (with and without limbs laid
// along the base's parts, OptimizerOptions::LimbAlignment::Best), those runs are one search:
// their nodes are compared against each other, so they must be normalised by one D_m. Each
// run's own median differs (laid-along limbs deform about half as much, chair + octopus:
// D_m 0.084 against 0.180), and comparing totals normalised by different D_m would favour
// whichever run met the larger deformations.

#include "optimize/CorrespondenceSearch.h"

#include <vector>

namespace zm {

/// A node's D of Eq. 3 before normalisation (its D_m-normalised term × `normalizer`, the D_m
/// it was divided by), from the terms that declare they divide by D_m
/// (EnergyTerm::normalisedBySearchDm); −1 when it has none finite and positive.
double rawDeformation(const CorrespondenceNode& node, double normalizer);

/// The upper median (the element at size/2 once sorted), as D_m takes it. v is not empty.
double upperMedian(std::vector<double> v);

/// The raw deformations (value × the run's D_m) a run's D_m is the median of: its sampled
/// descents' tips when it sampled, else every deforming node (not roots, not placements).
std::vector<double> rawSearchDeformations(const CorrespondenceSearchResult& result);

/// The median of rawSearchDeformations over all the runs; 0 when none deformed.
double jointDeformationNormalizer(const std::vector<const CorrespondenceSearchResult*>& runs);

/// Rescales every node's D_m-normalised terms (and its φ's normaliser) to `normalizer`,
/// and re-selects the best node under `weights`. normalizer ≤ 0 leaves the run unchanged.
void renormalizeSearch(CorrespondenceSearchResult& result, double normalizer, const EnergyWeights& weights);

}  // namespace zm
