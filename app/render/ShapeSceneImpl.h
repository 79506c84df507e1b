#pragma once
// Internal to app/render: the VTK side of ShapeScene, for VtkOpenGLWidget. Do not include
// outside app/render (it pulls in VTK headers).
#include "render/ShapeScene.h"

#include "raster/Image.h"
#include "shape/Shape.h"

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace zm::render {

struct SlotActors {
    bool present = false;
    Shape shape;  // a copy: recolouring (mode, highlight) needs labels and segments
    vtkSmartPointer<vtkPolyData> surface;  // cell i = face i of the shape
    vtkSmartPointer<vtkActor> surfaceActor;
    vtkSmartPointer<vtkActor> jointsActor, bonesActor;  // in the overlay renderer
    Eigen::AlignedBox3d bounds;  // of the mesh in its own coordinates
    UpAxis up;
    int highlight = -1;
    std::array<double, 3> offset{0, 0, 0};
    double scale = 1;
};

struct ShapeScene::Impl {
    vtkNew<vtkRenderer> renderer;  // layer 0: surfaces
    vtkNew<vtkRenderer> overlay;   // layer 1: skeletons, always visible
    vtkNew<vtkTextActor> legend;
    std::array<SlotActors, SlotCount> entries;
    SceneColorMode mode = SceneColorMode::Segments;
    bool skeletonVisible = true;
    vtkSmartPointer<vtkActor> placement;  // the evaluated animal placement, base frame
    bool placementVisible = true;
    vtkSmartPointer<vtkActor> result;     // the merged design result, base frame
    bool resultVisible = true;
    vtkSmartPointer<vtkActor> gash;       // red gash curves over the result (overlay layer)
    int gashSegments = 0;
    bool gashVisible = true;
    std::function<void()> changed;

    void notify() const {
        if (changed) changed();
    }
    void recolor(int slot);
    void layout();
    void updateVisibility();
    void updateLegend();
    UpAxis viewUp() const;
};

}  // namespace zm::render
