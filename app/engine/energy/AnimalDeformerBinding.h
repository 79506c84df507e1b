#pragma once
// Choosing and binding an animal's deformer. The engine knows no deformer by name: the
// animal's annotations name one (ShapeAnnotations::deformerId(): "lbs", "ffd" or a plugin's
// type, SDK 1.3), the plugin host makes it, and it is bound to the problem's rig. Handle
// counts and the handle display come from the bound deformer.
#include "energy/DesignProblem.h"
#include "pluginhost/PluginHost.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace zm {

/// Throws InputError naming `where` (the animal's file or name) when the annotations choose
/// no deformer or one that no loaded plugin provides; the message lists the loaded ids.
void requireDeformer(const PluginHost& host, const ShapeAnnotations& annotations, const std::string& where);

/// The problem's deformer, bound to the proxy rig (or the full-resolution rig) with the
/// problem's deformer parameters. Throws as requireDeformer (naming the animal), InputError
/// when the deformer refuses the rig, PluginError when it fails.
std::unique_ptr<GuardedDeformer> bindAnimalDeformer(const DesignProblem& problem, PluginHost& host,
                                                    bool fullResolution = false);

/// What the studio draws of an animal's handles: the rest positions (base frame) and the
/// deformer's edges between them (SDK 1.3 handleEdges(); empty for older plugins).
struct HandleDisplay {
    std::vector<Vec3> handles;
    std::vector<std::array<int, 2>> edges;
};
HandleDisplay handleDisplay(const DesignProblem& problem, PluginHost& host);

}  // namespace zm
