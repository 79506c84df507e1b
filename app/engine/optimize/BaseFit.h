#pragma once
// The base's share of φ(c) (issue 14): the base deformation model's scales φ_b fitted so
// that each paired base segment takes roughly the place and size of the animal segment
// paired with it — a chair whose four legs stand as far apart as a horse's, legs as long
// as the horse's. The paper's φ(c) deforms only the animal and leaves the base to the
// refinement (Figs. 12b, 15 show how far the base then moves); fitting the base here too
// means a correspondence such as "legs → legs" is judged by what it becomes after both
// shapes meet half way, not by how far a skeleton must splay to reach a rest chair.
//
// Inputs: for each pair, the base segment's points (rest base proxy) and the animal
// segment's points as placed by the correspondence's similarity (σ, turn, translation).
// Each point set is summarised by its mean and per-axis standard deviation (a box).
// Residuals per pair, in units of the base diagonal: the deformed base box's centre minus
// the animal box's centre, and its half-sizes minus the animal's; plus a pull of every
// log-scale towards 0 (weight `regularisation`), so the base moves only as far as the
// correspondence asks, and the Eq. (4) energy of the result stays small. Solved by
// Levenberg–Marquardt on the log-scales with a forward-difference Jacobian (a base model
// has a few to a few tens of variables; every evaluation is one factorised solve).
#include "deform/BaseDeformation.h"

#include <vector>

namespace zm {

struct PointBox {
    Vec3 centre = Vec3::Zero();
    Vec3 spread = Vec3::Zero();  ///< per-axis standard deviation
};
PointBox pointBox(const std::vector<Vec3>& points);

struct BaseFitPair {
    int denseSegment = 0;  ///< base segment (dense index of the base model)
    PointBox base;         ///< of the base segment's rest points
    PointBox animal;       ///< of the animal segment's placed points
    double weight = 1;
};

struct BaseFitOptions {
    double regularisation = 0.05;  ///< pull of each log-scale towards 0, relative to the residuals
    double minScale = 0.5, maxScale = 2.0;
    int iterations = 15;
    /// Weight of the parts' attachment (Section 6.2): residuals T_P(v) − T_Q(v) at the shared
    /// vertices of adjacent parts (BaseDeformationModel::adjacencyMismatch), over the
    /// diagonal, so that the fit narrows a seat only with the back its armrests also hold.
    double adjacencyWeight = 3.0;
};

/// The fitted parameters (same layout as BaseDeformationModel::restParameters()), starting
/// from `start` (rest when empty). Returns the rest parameters for a model without any.
std::vector<double> fitBaseToCorrespondence(const BaseDeformationModel& model, const std::vector<BaseFitPair>& pairs,
                                            double diagonal, const BaseFitOptions& options = {},
                                            std::vector<double> start = {});

}  // namespace zm
